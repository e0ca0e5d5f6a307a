// Command-line options of the Linux programs (skid-fw; the simulator's skid-sim and skid-plant use the same):
// values are parsed whole and range-checked, and every error names the option. A number is a decimal literal
// and nothing else ("5abc", "", " 5", "nan", "inf" are refused); an integer has no fraction or exponent.
// Errors are OptionError, which the programs report as usage errors (exit code 2).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "config/interval.hpp"

namespace skid::cli {

class OptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A real number within range: "--watchdog-s must be a number in (0, 86400] (got 'abc')".
double number_option(const std::string& option, const std::string& text, const config::Interval& range);

/// A whole number within [lo, hi]: "--cpu must be an integer in [0, 1023] (got '1.5')".
long integer_option(const std::string& option, const std::string& text, long lo, long hi);

/// A whole non-negative number within [lo, hi] over the full 64 bits (counts, seeds):
/// "--seed must be an integer in [0, 18446744073709551615] (got '-1')".
std::uint64_t unsigned_option(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi);

/// A text that must not be empty (a directory, a file or interface name): "--out needs a non-empty value".
std::string nonempty_option(const std::string& option, const std::string& text);

/// The word after option argv[i], advancing i: "--out needs a value" when there is none.
std::string option_value(int argc, char** argv, int& i, const std::string& option);

}  // namespace skid::cli
