#include "cli/cli_options.hpp"

#include <charconv>
#include <system_error>

namespace skid::cli {
namespace {

std::string got(const std::string& text) { return " (got '" + text + "')"; }

}  // namespace

double number_option(const std::string& option, const std::string& text, const config::Interval& range) {
  double v = 0;
  const char* const end = text.data() + text.size();
  // from_chars: no leading spaces or '+', no "nan"/"inf" accepted below, the whole text or nothing.
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::general);
  const std::string allowed = range.bounded() ? std::string(range.text) : std::string("a finite number");
  if (text.empty() || ec != std::errc() || ptr != end || !range.contains(v))
    throw OptionError(option + " must be a number " + (range.has_lo && range.has_hi ? "in " : "") + allowed +
                      got(text));
  return v;
}

long integer_option(const std::string& option, const std::string& text, long lo, long hi) {
  long v = 0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);
  if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi)
    throw OptionError(option + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
                      got(text));
  return v;
}

std::uint64_t unsigned_option(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi) {
  std::uint64_t v = 0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v, 10);  // no sign accepted for an unsigned type
  if (text.empty() || ec != std::errc() || ptr != end || v < lo || v > hi)
    throw OptionError(option + " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" +
                      got(text));
  return v;
}

std::string nonempty_option(const std::string& option, const std::string& text) {
  if (text.empty()) throw OptionError(option + " needs a non-empty value");
  return text;
}

std::string option_value(int argc, char** argv, int& i, const std::string& option) {
  if (i + 1 >= argc) throw OptionError(option + " needs a value");
  return argv[++i];
}

}  // namespace skid::cli
