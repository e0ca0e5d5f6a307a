// libFuzzer target: the scenario parser (sim_host/scenario, through the robot file loader). YAML text in;
// the only allowed outcomes are a scenario that passed its checks or the loader's ConfigFileError with a
// message naming the file. Any other exception, a crash, a leak or undefined behaviour is a finding. A
// scenario that loads is checked again (check() must pass) and written back as its robot file, which must
// load to the same robot file text. The included-file form (robot: FILE) is not followed: the text is
// parsed as "fuzz.yaml" in a directory where FILE does not exist, which is one more error path.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "config_file/config_file_error.hpp"
#include "config_file/robot_file.hpp"
#include "fuzz_input.hpp"
#include "scenario/scenario_parser.hpp"

using namespace skid;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sim::Scenario sc;
  try {
    sc = sim::parse_scenario(text, "/nonexistent-fuzz-dir/fuzz.yaml");
  } catch (const config_file::ConfigFileError& e) {
    SKID_FUZZ_CHECK(std::strncmp(e.what(), "/nonexistent-fuzz-dir/", 22) == 0);
    return 0;
  }
  SKID_FUZZ_CHECK(sc.check().ok());
  const std::string robot = config_file::robot_config_yaml(sc.robot, "");
  const app::RobotConfig back = config_file::parse_robot_config(robot, "robot.yaml");
  SKID_FUZZ_CHECK(config_file::robot_config_yaml(back, "") == robot);
  return 0;
}
