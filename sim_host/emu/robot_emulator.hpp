// The robot as the bus sees it: four emulated CiA 402 drives, the localization node and the plant
// (sim_host/plant RobotPlant: vehicle dynamics, motor envelope, held torque targets), following the
// timing contract of docs/timing.md on every SYNC:
//   - the run starts at the first SYNC at which all four drives are in operation enabled (k = 0); until
//     then the plant holds the scenario's initial state;
//   - on SYNC k > 0 (k <= K = duration / T) the plant integrates [t_{k-1}, t_k] with the torques the
//     drives hold (event-driven targets: what arrived after SYNC k-1; synchronous targets: latched at
//     SYNC k-1), then synchronous targets are latched, then the nodes report the values at t_k:
//     heartbeats when due, the drives' TPDO2 (position) and TPDO1 (statusword, torque applied over the
//     last substep, velocity), the localization TPDO1/TPDO2 last (the firmware's cycle completes on them);
//   - the nodes' time is the SYNC count times T (lock-step: nothing else advances it, so runs are
//     repeatable); in a real-time run it is a wall clock instead (set_node_clock(): heartbeats, the drives'
//     heartbeat consumer of the master, the target RPDO deadline, the SYNC window run on it, poll() checks
//     them). When the bus falls silent in a lock-step run (the firmware died), on_silence() lets the nodes'
//     time run on from where it stood by the silence's length, so that the drives see the master's heartbeat
//     missing as they would on the robot (docs/hil.md);
//   - each drive, each SYNC: its length against 0x1019 (a SYNC of the wrong length is ignored by the node,
//     EMCY 0x8240), its supervision timers, a quick stop in progress completes.
// The truth is sampled every log_period (PlantObserver -> <stem>.plant.csv) and the RMS of the true
// pose error (8) accumulated at substep resolution over the scenario's window; divergence stops the
// integration and faults every drive (EMCY 0xFF00), which stops the firmware.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "canopen/frame_sink.hpp"
#include "hal/clock.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "emu/drive_emulator.hpp"
#include "emu/localization_emulator.hpp"
#include "plant/reference_path.hpp"
#include "plant/robot_plant.hpp"
#include "scenario/scenario.hpp"
#include "sim/error_accumulator.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::emu {

/// EMCY error code of the emulated drives when the plant diverged (manufacturer-specific range).
inline constexpr std::uint16_t kEmcyPlantDiverged = 0xFF00;

struct PlantSample {
  std::uint64_t k = 0;
  double t_s = 0;
  sim::State truth;
  Eigen::Vector3d p_tilde = Eigen::Vector3d::Zero();  ///< true pose error (8)
  model::WheelTorques<double> torque_applied{{0, 0, 0, 0}};
  sim::Input u_applied = sim::Input::Zero();
  sim::FrictionAt friction{0, 0};
  double path_distance_m = 0;  ///< distance from z to the reference path (plant/reference_path.hpp)
};

class PlantObserver {
 public:
  virtual void on_plant_sample(const PlantSample& s) = 0;
  /// Every period after the run's end while the drives still get SYNC (the master's stop: its braking, the
  /// drives' quick stop): the plant moves on, k counts on from K; not part of the run's metrics.
  virtual void on_stop_sample(const PlantSample& /*s*/) {}

 protected:
  ~PlantObserver() = default;
};

struct EmulatorResult {
  bool started = false;
  bool completed = false;  ///< integrated up to t_K without divergence
  bool diverged = false;
  std::string failure;     ///< "diverged at t = ... s: reason"
  double t_end_s = 0;
  double rms[3] = {0, 0, 0};
  double rms_window_covered_s = 0;
  double path_rms_m = 0;             ///< RMS distance from z to the reference path over metrics.path_window_s
  double max_path_distance_m = 0;    ///< over the same window
  double max_abs_omega_radps = 0;    ///< largest |omega| after t = 0
  double max_wheel_speed_radps = 0;  ///< largest |wheel speed| after t = 0
  double peak_torque_nm = 0;         ///< largest |torque| a motor delivered
};

class RobotEmulator {
 public:
  /// period_us: T; the scenario gives the plant, the motors, the duration, the log period and the emulated
  /// drives' options (drives.dummy_mapping).
  RobotEmulator(const sim::Scenario& sc, const canopen::RobotBusLayout& layout, std::uint32_t period_us);

  void set_observer(PlantObserver* observer) { observer_ = observer; }
  /// The nodes' time runs on this clock instead of the SYNC count (skid-plant against a real-time skid-fw,
  /// where SYNC periods may be skipped): heartbeats, the drives' supervision timers; then call poll()
  /// regularly. Null: SYNC-count time (lock-step).
  void set_node_clock(const hal::Clock* clock) { node_clock_ = clock; }
  /// With a node clock: heartbeats, supervision timers and quick stops at its time (no-op without one).
  void poll(canopen::FrameSink& sink);
  /// Lock-step: no frame for silent_us (wall time) since the last one. The nodes' time runs on from the time
  /// of the last frame by silent_us: heartbeats, supervision timers (the master's heartbeat, the target
  /// deadline), quick stops. No-op with a node clock.
  void on_silence(std::uint64_t silent_us, canopen::FrameSink& sink);
  /// The nodes' time now.
  std::uint64_t node_time_us() const { return node_us_; }
  /// The drives' heartbeat consumer time of the master (0x1016 sub 1 of drive 1, as the firmware wrote it)
  /// [us]; 0 when not configured.
  std::uint64_t master_consumer_time_us() const;

  /// Every frame on the bus (the emulator's own frames are not fed back).
  void on_frame(const hal::CanFrame& frame, canopen::FrameSink& sink);

  /// Fault injection: the localization reports X + dx, Y + dy, or (frozen) repeats what it last reported, or
  /// (no_fix, before the freeze) has no valid estimate: its X, Y are NaN and it sends "no fix".
  void set_localization_fault(double dx_m, double dy_m, bool frozen, bool no_fix = false) {
    loc_dx_m_ = dx_m;
    loc_dy_m_ = dy_m;
    loc_frozen_ = frozen;
    loc_no_fix_ = no_fix;
  }

  bool started() const { return started_; }
  std::uint64_t cycle() const { return k_; }
  std::uint64_t cycles() const { return cycles_; }
  std::uint64_t syncs() const { return syncs_; }
  /// An NMT stop reached the drives after the run had started.
  bool stopped_after_run() const { return stopped_after_run_; }
  EmulatorResult result() const;

  DriveEmulator& drive(int wheel) { return *drive_[wheel]; }
  LocalizationEmulator& localization() { return *loc_; }
  const sim::RobotPlant& robot() const { return robot_; }

 private:
  void on_sync(const canopen::SyncMessage& sync, canopen::FrameSink& sink);
  bool track(double t_s, const sim::State& x);
  void track_path(double t_s);
  void sample();
  PlantSample plant_sample() const;

  sim::Scenario sc_;
  canopen::RobotBusLayout layout_;
  sim::Plant plant_;
  sim::RobotPlant robot_;
  trajectory::AnyTrajectory<double> traj_;
  std::unique_ptr<DriveEmulator> drive_[canopen::kWheelCount];
  std::unique_ptr<LocalizationEmulator> loc_;
  PlantObserver* observer_ = nullptr;
  const hal::Clock* node_clock_ = nullptr;
  void advance_nodes(std::uint64_t now_us, canopen::FrameSink& sink, bool heartbeats);
  std::uint64_t node_us_ = 0;          ///< the nodes' time, monotonic
  std::uint64_t silence_base_us_ = 0;  ///< the nodes' time at the last frame

  double period_s_;
  std::uint64_t cycles_;
  std::uint64_t log_every_;
  std::uint64_t syncs_ = 0;
  std::uint64_t k_ = 0;
  std::uint64_t stop_k_ = 0;  ///< periods integrated after the run's end (the stop)
  double loc_dx_m_ = 0, loc_dy_m_ = 0;
  bool loc_frozen_ = false;
  bool loc_no_fix_ = false;
  bool started_ = false;
  bool diverged_ = false;
  bool stopped_after_run_ = false;
  double t_end_s_ = 0;
  std::string failure_;
  sim::ErrorAccumulator acc_;
  sim::ReferencePath path_;
  sim::ErrorAccumulator path_acc_;  ///< the path distance in its first component
  double path_distance_ = 0;
  double max_path_distance_m_ = 0;
  double max_abs_omega_ = 0;
  double max_wheel_speed_ = 0;
  double peak_torque_ = 0;
  double position_rad_[canopen::kWheelCount] = {0, 0, 0, 0};
};

}  // namespace skid::emu
