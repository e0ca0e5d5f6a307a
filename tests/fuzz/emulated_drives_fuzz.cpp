// libFuzzer target: the emulated robot's frame handler (sim_host/emu: RobotEmulator::on_frame, which
// passes NMT, SDO, SYNC and PDO frames to the four DriveEmulator and the LocalizationEmulator). Arbitrary
// frames, and a valid SYNC every few records so that the plant integrates with whatever targets the
// frames set. Invariants: each drive is in a defined CiA 402 state; its torque target is finite and
// within its 0x6072 limit; nothing crashes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "app/robot_config.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/frame_sink.hpp"
#include "emu/robot_emulator.hpp"
#include "fuzz_input.hpp"
#include "scenario/scenario_parser.hpp"

using namespace skid;

namespace {

constexpr const char* kScenario = R"(name: fuzz
duration_s: 1
terrain: {type: constant, mu: 0.9, fr: 0.1}
initial_state: {X_m: 0, Y_m: 0, theta_rad: 0, vx_mps: 0, vy_mps: 0, omega_radps: 0}
trajectory: {type: circle, center_m: [0, 0], radius_m: 1, rate_radps: 1}
timing: {substep_s: 1.0e-4, rate_hz: 500}
)";

struct Discard final : canopen::FrameSink {
  std::uint64_t n = 0;
  bool send(const hal::CanFrame&, std::uint64_t) override {
    ++n;
    return true;
  }
};

const sim::Scenario& scenario() {
  static const sim::Scenario* sc = new sim::Scenario(sim::parse_scenario(kScenario, "fuzz.yaml"));
  return *sc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const sim::Scenario& sc = scenario();
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  emu::RobotEmulator robot(sc, layout, sc.robot.timing.period_us());
  Discard sink;
  std::uint8_t counter = 0;
  fuzz::RecordReader in(data, size);
  fuzz::Record r;
  while (in.next(r)) {
    robot.on_frame(r.frame, sink);
    if (r.op == 7) {
      counter = static_cast<std::uint8_t>(counter % layout.sync_counter_overflow + 1);
      robot.on_frame(canopen::encode_sync(layout.sync_cob_id, counter), sink);
    }
    for (int w = 0; w < canopen::kWheelCount; ++w) {
      const emu::DriveEmulator& d = robot.drive(w);
      const double t = d.torque_target_nm();
      SKID_FUZZ_CHECK(std::isfinite(t));
      const double limit = static_cast<double>(d.od().get(0x6072, 0)) * 1e-3 * d.rated_torque_nm();
      SKID_FUZZ_CHECK(std::fabs(t) <= limit * (1 + 1e-12));
      SKID_FUZZ_CHECK(static_cast<int>(d.device().state()) < canopen::kCia402StateCount);
    }
  }
  return 0;
}
