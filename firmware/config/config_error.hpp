// Result of checking a configuration against its allowed ranges: names the offending key and the range, so
// that a caller (a file loader, the firmware's start-up) can report it verbatim as "<path>: must be <allowed>".
// The base layer of the core: every other layer may include it, it includes nothing of the project.
//
// The key is written as the configuration file writes it: `field` is the key in its own struct ("k11"), `index`
// and `index2` name an entry of a list or matrix ("Kp[0]", "Kp[0][1]"), `member` a column of a record list
// ("waypoints[3].t_s"), and `sections` the enclosing keys ("controllers", "iol"), added by in_section() as the
// error travels up through the checks of the enclosing structs.
#pragma once

#include <cstddef>

namespace skid::config {

struct ConfigError {
  static constexpr int kMaxSections = 4;

  const char* field = nullptr;    ///< key relative to the config, e.g. "k11"; null when valid
  const char* allowed = nullptr;  ///< human-readable allowed range, e.g. "> 0"
  int index = -1;                 ///< list entry or matrix row, -1: none
  int index2 = -1;                ///< matrix column, -1: none
  const char* member = nullptr;   ///< column of a record list entry, e.g. "t_s"; null: none
  const char* sections[kMaxSections] = {};  ///< enclosing section keys, outermost first

  constexpr bool ok() const { return field == nullptr; }

  /// The same error as seen from the struct that holds this one under `key` (prepended to the path). When
  /// the path is already kMaxSections deep the outermost keys are dropped.
  constexpr ConfigError in_section(const char* key) const {
    if (ok() || key == nullptr) return *this;
    ConfigError e = *this;
    if (e.sections[kMaxSections - 1] != nullptr) return e;
    for (int i = kMaxSections - 1; i > 0; --i) e.sections[i] = e.sections[i - 1];
    e.sections[0] = key;
    return e;
  }

  /// Writes the dotted path ("controllers.iol.Kp[0][1]") into out, NUL-terminated and truncated to fit;
  /// returns its length (without truncation).
  constexpr std::size_t write_path(char* out, std::size_t capacity) const {
    std::size_t n = 0;
    auto put = [&](char c) {
      if (n + 1 < capacity) out[n] = c;
      ++n;
    };
    auto text = [&](const char* s) {
      while (s != nullptr && *s != '\0') put(*s++);
    };
    auto number = [&](int v) {
      char digits[12];
      int d = 0;
      do {
        digits[d++] = static_cast<char>('0' + v % 10);
        v /= 10;
      } while (v > 0 && d < 12);
      while (d > 0) put(digits[--d]);
    };
    for (const char* s : sections) {
      if (s == nullptr) continue;
      text(s);
      put('.');
    }
    text(field);
    if (index >= 0) put('['), number(index), put(']');
    if (index2 >= 0) put('['), number(index2), put(']');
    if (member != nullptr) put('.'), text(member);
    if (capacity > 0) out[n < capacity ? n : capacity - 1] = '\0';
    return n;
  }
};

}  // namespace skid::config
