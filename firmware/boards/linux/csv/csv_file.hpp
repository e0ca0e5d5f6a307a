// A CSV file written row by row. Numbers are printed with std::to_chars (locale-independent, deterministic),
// 10 significant digits, NaN as "nan": every process that writes the same values writes the same bytes.
#pragma once

#include <cstdio>
#include <string>

namespace skid::csv {

class File {
 public:
  File() = default;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();
  /// Opens for writing; false with errno set on failure.
  bool open(const std::string& path);
  void header(const char* text);
  void field(double v);
  void field(const char* s);
  void end_row();
  bool close();  ///< flushes; false on a write error

 private:
  std::FILE* f_ = nullptr;
  bool first_ = true;
};

}  // namespace skid::csv
