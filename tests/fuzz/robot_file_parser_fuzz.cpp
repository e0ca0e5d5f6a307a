// libFuzzer target: the robot file loader (firmware/boards/linux/config_file). YAML text in; the only
// allowed outcomes are a robot configuration that passed its checks or a ConfigFileError naming the file.
// A configuration that loads is written back and must read back to the same text (the writer is exact).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "config_file/config_file_error.hpp"
#include "config_file/robot_file.hpp"
#include "fuzz_input.hpp"

using namespace skid;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  app::RobotConfig robot;
  try {
    robot = config_file::parse_robot_config(text, "robot.yaml");
  } catch (const config_file::ConfigFileError& e) {
    SKID_FUZZ_CHECK(std::strncmp(e.what(), "robot.yaml", 10) == 0);
    return 0;
  }
  SKID_FUZZ_CHECK(robot.check().ok());
  const std::string written = config_file::robot_config_yaml(robot, "");
  const app::RobotConfig back = config_file::parse_robot_config(written, "robot.yaml");
  SKID_FUZZ_CHECK(config_file::robot_config_yaml(back, "") == written);
  return 0;
}
