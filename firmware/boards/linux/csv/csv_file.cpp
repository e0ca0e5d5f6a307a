#include "csv/csv_file.hpp"

#include <charconv>
#include <cmath>

namespace skid::csv {

File::~File() {
  if (f_ != nullptr) std::fclose(f_);
}

bool File::open(const std::string& path) {
  f_ = std::fopen(path.c_str(), "w");
  return f_ != nullptr;
}

void File::header(const char* text) { std::fprintf(f_, "%s\n", text); }

void File::field(double v) {
  char buf[40];
  if (!first_) std::fputc(',', f_);
  first_ = false;
  if (std::isnan(v)) {
    std::fputs("nan", f_);
    return;
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
  std::fwrite(buf, 1, static_cast<std::size_t>(r.ptr - buf), f_);
}

void File::field(const char* s) {
  if (!first_) std::fputc(',', f_);
  first_ = false;
  std::fputs(s, f_);
}

void File::end_row() {
  std::fputc('\n', f_);
  first_ = true;
}

bool File::close() {
  if (f_ == nullptr) return true;
  const bool ok = std::fflush(f_) == 0 && std::ferror(f_) == 0;
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  return ok && closed;
}

}  // namespace skid::csv
