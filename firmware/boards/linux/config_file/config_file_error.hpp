// The error of every configuration file loader (robot files, scenarios): the message names the file, the key
// as the file writes it, what is allowed and, where known, the line: "robot.yaml: vehicle.d0_m: must be < a_m
// (0 < d0_m < a_m, section 2.2); got 0.5 (line 4)".
#pragma once

#include <stdexcept>

namespace skid::config_file {

class ConfigFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace skid::config_file
