// The key a config::ConfigError names, as the file writes it ("controllers.iol.Kp[0][1]", "waypoints[2].t_s").
#pragma once

#include <string>

#include "config/config_error.hpp"

namespace skid::test {

inline std::string path_of(const config::ConfigError& e) {
  char buf[128];
  e.write_path(buf, sizeof buf);
  return buf;
}

}  // namespace skid::test
