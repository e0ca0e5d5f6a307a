// The allowed values of a parameter as an interval, written once as text ("> 0", "[1e-6, 1e-2]", "(0, 3600]")
// and parsed at compile time: the text is what messages and the docs show, the bounds are what check()
// compares against. "" means any finite number. Every value must be finite whatever the interval.
//
// Numbers in the text are decimal literals whose significand has at most 15 digits and whose exponent is
// within +-22, so that the parse is exact (one correctly rounded multiplication or division by an exact power
// of ten). A malformed text is a compile error: interval() is consteval and calls a function that is not
// constexpr where the text does not parse.
#pragma once

#include <cstdint>
#include <limits>

namespace skid::config {

struct Interval {
  const char* text = "";  ///< as written: "", "> 0", ">= 0", "< 5", "<= 5", "[a, b]", "(a, b]", "[a, b)", "(a, b)"
  double lo = 0.0;
  double hi = 0.0;
  bool has_lo = false;
  bool has_hi = false;
  bool lo_open = false;
  bool hi_open = false;

  constexpr bool bounded() const { return has_lo || has_hi; }

  /// v is finite and within the bounds.
  constexpr bool contains(double v) const {
    if (!(v == v) || v == std::numeric_limits<double>::infinity() || v == -std::numeric_limits<double>::infinity())
      return false;
    if (has_lo && (lo_open ? !(v > lo) : !(v >= lo))) return false;
    if (has_hi && (hi_open ? !(v < hi) : !(v <= hi))) return false;
    return true;
  }
};

namespace detail {

/// Not constexpr: reaching it while evaluating interval() makes the interval's text a compile error.
void interval_text_is_malformed();

consteval void skip_spaces(const char*& p) {
  while (*p == ' ') ++p;
}

consteval double exact_power_of_ten(int e) {
  double v = 1.0;
  for (int i = 0; i < e; ++i) v *= 10.0;  // exact up to 1e22
  return v;
}

consteval double parse_decimal(const char*& p) {
  bool negative = false;
  if (*p == '-' || *p == '+') negative = *p++ == '-';
  std::uint64_t significand = 0;
  int digits = 0, exponent = 0;
  bool any = false;
  for (; *p >= '0' && *p <= '9'; ++p, any = true) {
    significand = significand * 10u + static_cast<std::uint64_t>(*p - '0');
    if (significand != 0) ++digits;
  }
  if (*p == '.') {
    ++p;
    for (; *p >= '0' && *p <= '9'; ++p, any = true) {
      significand = significand * 10u + static_cast<std::uint64_t>(*p - '0');
      if (significand != 0) ++digits;
      --exponent;
    }
  }
  if (!any) interval_text_is_malformed();
  if (*p == 'e' || *p == 'E') {
    ++p;
    bool negative_exponent = false;
    if (*p == '-' || *p == '+') negative_exponent = *p++ == '-';
    int e = 0;
    if (!(*p >= '0' && *p <= '9')) interval_text_is_malformed();
    for (; *p >= '0' && *p <= '9'; ++p) e = e * 10 + (*p - '0');
    exponent += negative_exponent ? -e : e;
  }
  if (digits > 15 || exponent > 22 || exponent < -22) interval_text_is_malformed();
  const double m = static_cast<double>(significand);
  const double v = exponent >= 0 ? m * exact_power_of_ten(exponent) : m / exact_power_of_ten(-exponent);
  return negative ? -v : v;
}

}  // namespace detail

/// Parses an interval text at compile time.
consteval Interval interval(const char* text) {
  Interval r;
  r.text = text;
  const char* p = text;
  detail::skip_spaces(p);
  if (*p == '\0') return r;
  if (*p == '>' || *p == '<') {
    const bool lower = *p == '>';
    ++p;
    bool open = true;
    if (*p == '=') {
      open = false;
      ++p;
    }
    detail::skip_spaces(p);
    const double v = detail::parse_decimal(p);
    if (lower) {
      r.has_lo = true;
      r.lo = v;
      r.lo_open = open;
    } else {
      r.has_hi = true;
      r.hi = v;
      r.hi_open = open;
    }
  } else if (*p == '[' || *p == '(') {
    r.lo_open = *p == '(';
    ++p;
    detail::skip_spaces(p);
    r.lo = detail::parse_decimal(p);
    detail::skip_spaces(p);
    if (*p != ',') detail::interval_text_is_malformed();
    ++p;
    detail::skip_spaces(p);
    r.hi = detail::parse_decimal(p);
    detail::skip_spaces(p);
    if (*p != ']' && *p != ')') detail::interval_text_is_malformed();
    r.hi_open = *p == ')';
    ++p;
    r.has_lo = r.has_hi = true;
    if (!(r.lo < r.hi)) detail::interval_text_is_malformed();
  } else {
    detail::interval_text_is_malformed();
  }
  detail::skip_spaces(p);
  if (*p != '\0') detail::interval_text_is_malformed();
  return r;
}

}  // namespace skid::config
