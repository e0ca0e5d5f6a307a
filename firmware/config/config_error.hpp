// Result of checking a configuration against its allowed ranges: names the offending field and the
// range, so that a caller (a file loader, the firmware's start-up) can report it verbatim. The base layer
// of the core: every other layer may include it, it includes nothing of the project.
#pragma once

namespace skid::config {

struct ConfigError {
  const char* field = nullptr;    ///< name relative to the config, as the file writes it, e.g. "k11"; null when valid
  const char* allowed = nullptr;  ///< human-readable allowed range, e.g. "> 0"

  constexpr bool ok() const { return field == nullptr; }
};

}  // namespace skid::config
