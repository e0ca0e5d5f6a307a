// A fixed-capacity text line for semihosting output: no printf (newlib's allocates), no heap.
#pragma once

#include <cstdint>

#include "semihosting.hpp"

namespace skid::board {

class TextLine {
 public:
  TextLine& operator<<(const char* s) {
    while (*s != '\0') put(*s++);
    return *this;
  }

  TextLine& operator<<(std::int64_t v) {
    if (v < 0) {
      put('-');
      return *this << static_cast<std::uint64_t>(-v);
    }
    return *this << static_cast<std::uint64_t>(v);
  }
  TextLine& operator<<(int v) { return *this << static_cast<std::int64_t>(v); }

  TextLine& operator<<(std::uint64_t v) {
    char digits[20];
    int n = 0;
    do {
      digits[n++] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    } while (v != 0u);
    while (n > 0) put(digits[--n]);
    return *this;
  }
  TextLine& operator<<(std::uint32_t v) { return *this << static_cast<std::uint64_t>(v); }

  /// Scientific notation with 4 significant digits, e.g. -1.234e-05; "nan"/"inf" as such.
  TextLine& sci(double v) {
    if (v != v) return *this << "nan";
    if (v < 0) {
      put('-');
      v = -v;
    }
    if (v > 1e300) return *this << "inf";
    int exp10 = 0;
    if (v != 0.0) {
      while (v >= 10.0) v /= 10.0, ++exp10;
      while (v < 1.0) v *= 10.0, --exp10;
    }
    auto mant = static_cast<std::uint32_t>(v * 1000.0 + 0.5);
    if (mant >= 10000u) mant /= 10u, ++exp10;
    put(static_cast<char>('0' + mant / 1000u));
    put('.');
    put(static_cast<char>('0' + mant / 100u % 10u));
    put(static_cast<char>('0' + mant / 10u % 10u));
    put(static_cast<char>('0' + mant % 10u));
    put('e');
    return *this << exp10;
  }

  /// Writes the line (with a newline) to the semihosting console and clears it.
  void flush() {
    put('\n');
    buf_[len_] = '\0';
    semihosting::write0(buf_);
    len_ = 0;
  }

 private:
  void put(char c) {
    if (len_ < kCapacity) buf_[len_++] = c;
  }
  static constexpr int kCapacity = 159;
  char buf_[kCapacity + 1] = {};
  int len_ = 0;
};

}  // namespace skid::board
