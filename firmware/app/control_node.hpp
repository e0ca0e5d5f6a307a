// The firmware's control node: the application logic between the CAN bus and the controller, with no
// OS, heap or exceptions. Frames come in through on_frame(), time through on_time(); frames go out
// through a canopen::FrameSink. The node
//   - runs the start-up (canopen::StartupSequencer: NMT reset, boot-ups, SDO configuration, NMT start,
//     CiA 402 enable) and, from the enable phase on, the SYNC producer (period T);
//   - assembles each cycle's feedback: the four drive TPDO1 (statusword, torque, velocity) and the
//     localization TPDO1/2 (X, Y, theta, vx, vy, omega) that answer the current SYNC; theta is unwrapped;
//   - on complete feedback of SYNC k (k counted from the run start, the first SYNC at which all four
//     drives report operation enabled, docs/timing.md): reference = trajectory.sample(t_k), t_k = k T,
//     with the reference time governor (control/reference_governor.hpp, when enabled) the reference is
//     p_r(s) time-scaled instead; u = controller.step(ref, measured, T, actuation of the previous cycle),
//     u allocated to the four wheel torques within the envelope at the drives' reported wheel speeds and
//     0x6072 (control/wheel_allocation.hpp, eq. 9), encoded in the shared target RPDO 0x200 and sent with the next SYNC's due time
//     as its transmit deadline (the targets are stale after it); the SYNC's own deadline is the grid
//     time after it (canopen::SyncProducer); start-up and stop frames have none;
//   - after `cycles` periods logs the final state (controller evaluated, not stepped), sends zero
//     targets, disables the drives (CiA 402 disable voltage) and stops all nodes (NMT stop);
//   - on a fault (heartbeat timeout, EMCY with an error code, a drive leaving operation enabled,
//     feedback missing for max_missing_cycles cycles in a row, a start-up error, the CAN controller
//     bus-off) sends zero targets, quick stop to every drive and NMT stop, and enters kFailed with a
//     reason text;
//   - learns the CAN controller's error state from its loop (on_bus_state, every iteration): bus-off
//     is a fault, entering error-passive is counted.
// Lock-step hosts advance simulated time only while awaiting() is false (docs/timing.md).
//
// Scalar type: the node works in double (the bus codecs of canopen/robot_bus_layout.hpp are double);
// the controller interface is TrackingController<double>.
#pragma once

#include <cstddef>
#include <cstdint>

#include "canopen/301/emcy.hpp"
#include "canopen/301/heartbeat_consumer.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "canopen/startup_sequencer.hpp"
#include "config/config_error.hpp"
#include "control/actuation.hpp"
#include "control/reference_governor.hpp"
#include "control/tracking_controller.hpp"
#include "control/wheel_allocation.hpp"
#include "hal/can_bus.hpp"
#include "model/input_map.hpp"
#include "model/motor_envelope.hpp"
#include "model/vehicle_params.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::app {

struct ControlNodeConfig {
  canopen::StartupConfig startup;  ///< layout (node IDs, actuation delay), timeouts, 0x6072
  std::uint32_t period_us = 2000;  ///< T, the SYNC period (0x1006)
  std::uint64_t cycles = 0;        ///< run length K in periods: cycles 0..K-1 control, K logs and stops
  /// Real-time: the cycle's feedback is late when it completes more than this after the SYNC.
  std::uint32_t feedback_deadline_us = 1000;
  std::uint32_t max_missing_cycles = 3;  ///< consecutive cycles without complete feedback -> failed
  /// The envelope the allocation plans within (besides 0x6072); disabled by default: 0x6072 only.
  model::MotorEnvelope<double> motor = disabled_motor();
  control::AllocationConfig<double> allocation{};  ///< the priority when u_d lies outside the envelope
  /// The reference time governor; off by default (the robot configuration turns it on, app/robot_config.hpp).
  control::GovernorConfig<double> governor = disabled_governor();
  control::GovernorEnvelope<double> governor_envelope{};  ///< what its feed-forward cap knows of the vehicle

  config::ConfigError check() const;

  static model::MotorEnvelope<double> disabled_motor() {
    model::MotorEnvelope<double> m;
    m.enabled = false;
    return m;
  }
  static control::GovernorConfig<double> disabled_governor() {
    control::GovernorConfig<double> g;
    g.enabled = false;
    return g;
  }
};

enum class NodePhase : std::uint8_t { kIdle = 0, kStartup, kRunning, kFinished, kFailed };
const char* to_string(NodePhase p);

/// Bits of CycleRecord::feedback: drive TPDO1 of wheel w is bit w, localization TPDO1 bit 4, TPDO2 bit 5.
namespace feedback_bit {
inline constexpr std::uint8_t kLocalizationPose = 1u << 4;
inline constexpr std::uint8_t kLocalizationTwist = 1u << 5;
inline constexpr std::uint8_t kComplete = 0x3F;
}  // namespace feedback_bit

/// One control cycle as the controller saw it.
struct CycleRecord {
  std::uint64_t k = 0;  ///< cycle index from the run start
  double t_s = 0.0;     ///< t_k = k T
  bool final = false;   ///< k == cycles: logged, controller evaluated but not stepped, no targets
  trajectory::ReferenceSample<double> ref;
  model::StateVector<double> measured = model::StateVector<double>::Zero();  ///< decoded from the bus
  control::ControlOutput<double> control;
  model::WheelTorques<double> torque_command{{0, 0, 0, 0}};  ///< as sent: decoded back from the frame [N m]
  bool torque_clamped = false;    ///< the allocation could not follow u in some direction (limits.any())
  bool torque_saturated = false;  ///< a value saturated the INTEGER16 on the wire
  std::uint8_t feedback = 0;      ///< feedback_bit mask received for this SYNC
  bool late = false;              ///< feedback completed after feedback_deadline_us
  std::uint16_t statusword[canopen::kWheelCount] = {0, 0, 0, 0};
  // The envelope (docs/envelope.md).
  double s_s = 0.0;     ///< reference time s of ref (= t_s without the governor) [s]
  double sdot = 1.0;    ///< its rate
  Eigen::Vector2d u_achieved = Eigen::Vector2d::Zero();  ///< (F1, F2) of the allocated torques
  control::LimitFlags limits;  ///< the directions the allocation could not follow
};

class CycleObserver {
 public:
  virtual void on_cycle(const CycleRecord& r) = 0;

 protected:
  ~CycleObserver() = default;
};

struct NodeCounters {
  std::uint64_t cycles = 0;            ///< control cycles run (incl. the final one)
  std::uint64_t syncs_sent = 0;
  std::uint64_t late_feedback = 0;     ///< cycles whose feedback completed after the deadline
  std::uint64_t missing_feedback = 0;  ///< SYNC periods that ended without complete feedback
  std::uint64_t emcy = 0;              ///< EMCY frames received from watched nodes
  std::uint64_t heartbeat_timeouts = 0;
  std::uint64_t torque_clamps = 0;     ///< cycles whose allocation could not follow u (a limit flag set)
  std::uint64_t targets_sent = 0;      ///< target frames offered in control cycles (not the stop's zero targets)
  std::uint64_t tx_refused = 0;        ///< frames of the node the sink refused (deadline passed, bus-off, queue full)
  std::uint64_t error_passive = 0;     ///< times the CAN controller entered error-passive
  std::uint64_t bus_off = 0;           ///< times the CAN controller entered bus-off
};

class ControlNode {
 public:
  static constexpr std::size_t kReasonCapacity = 160;
  static constexpr std::uint64_t kStartupPollUs = 1000;  ///< start-up timeouts are checked every millisecond

  ControlNode(const ControlNodeConfig& config, const model::VehicleParams<double>& vehicle,
              const trajectory::AnyTrajectory<double>& trajectory, control::TrackingController<double>& controller,
              canopen::FrameSink& sink);

  void set_observer(CycleObserver* observer) { observer_ = observer; }

  /// Starts the start-up sequence (sends NMT reset communication).
  void start(std::uint64_t now_us);
  /// Feeds a received frame (now_us: receive time on the firmware clock).
  void on_frame(const hal::CanFrame& frame, std::uint64_t now_us);
  /// Time has reached now_us: timeouts, SYNC when due. Call at next_deadline_us() at the latest.
  void on_time(std::uint64_t now_us);
  /// The CAN controller's error state as the bus reports it (hal::CanBus::state()); the loops call it at
  /// every iteration. Entering bus-off while active is a fault ("CAN bus-off"): the node offers zero
  /// targets, quick stop and NMT stop as on every fault, but a bus-off controller refuses them (counted
  /// in tx_refused), so the drives keep their last targets until their own loss-of-master reaction
  /// (heartbeat consumer, 0x6007) stops them; the node does not retry. Entering error-passive is counted.
  void on_bus_state(hal::CanBusState state, std::uint64_t now_us);
  hal::CanBusState bus_state() const { return bus_state_; }
  std::uint64_t bus_state_since_us() const { return bus_state_since_us_; }  ///< when it was first reported

  NodePhase phase() const { return phase_; }
  bool active() const { return phase_ == NodePhase::kStartup || phase_ == NodePhase::kRunning; }
  const char* reason() const { return reason_; }  ///< why kFailed ("" otherwise)
  /// When on_time() must be called next: the next SYNC while SYNC runs, else kStartupPollUs after the last
  /// on_time() (frames do not move it, so that they cannot postpone the start-up timeouts).
  std::uint64_t next_deadline_us() const;
  /// True while a response is outstanding (boot-ups, an SDO reply, the current SYNC's feedback): a
  /// lock-step host must deliver frames, not advance time.
  bool awaiting() const;

  const ControlNodeConfig& config() const { return config_; }
  const NodeCounters& counters() const { return counters_; }
  const canopen::StartupSequencer& startup() const { return startup_; }
  const control::ReferenceGovernor<double>& governor() const { return governor_; }
  const canopen::SyncProducer& sync() const { return sync_; }
  std::uint64_t last_sync_us() const { return last_sync_us_; }   ///< time of the last SYNC sent
  std::uint64_t last_targets_us() const { return last_targets_us_; }  ///< time the last targets were sent
  std::uint64_t run_start_sync() const { return k0_sync_; }      ///< SYNC number (1-based) of t = 0

 private:
  void send_sync(std::uint64_t now_us);
  void run_cycle(std::uint64_t now_us);
  void finish_run();
  /// Ends the run: "what (node N) code 0x..: detail must be allowed at cycle k", the parts that are given.
  void fail(const char* what, std::uint8_t node, std::uint32_t code, const char* detail,
            const char* allowed = nullptr);
  void stop_outputs(bool quick_stop);
  void send_zero_targets();

  /// Every frame of the node and of its services goes out through this port; a frame the sink refuses
  /// is counted in NodeCounters::tx_refused.
  class TxPort final : public canopen::FrameSink {
   public:
    TxPort(canopen::FrameSink& sink, std::uint64_t& refused) : sink_(sink), refused_(refused) {}
    bool send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) override {
      if (sink_.send(frame, tx_deadline_us)) return true;
      ++refused_;
      return false;
    }

   private:
    canopen::FrameSink& sink_;
    std::uint64_t& refused_;
  };

  ControlNodeConfig config_;
  model::VehicleParams<double> vehicle_;
  const trajectory::AnyTrajectory<double>& trajectory_;
  control::TrackingController<double>& controller_;
  CycleObserver* observer_ = nullptr;

  canopen::StartupSequencer startup_;
  canopen::SyncProducer sync_;
  canopen::HeartbeatConsumer<canopen::kWheelCount + 1> heartbeat_;
  canopen::EmcyConsumer<canopen::kWheelCount + 1> emcy_;
  canopen::ThetaUnwrapper theta_;
  control::ReferenceGovernor<double> governor_;
  control::Actuation<double> actuation_;  ///< the previous cycle's allocation, for the controller and the governor

  NodePhase phase_ = NodePhase::kIdle;
  hal::CanBusState bus_state_ = hal::CanBusState::kErrorActive;
  std::uint64_t bus_state_since_us_ = 0;
  char reason_[kReasonCapacity] = {};
  NodeCounters counters_;
  TxPort tx_;
  std::uint64_t poll_us_ = 0;  ///< the last on_time() (or start()): start-up polls follow it, not the frames

  // per-SYNC feedback
  std::uint64_t sync_number_ = 0;   ///< SYNCs sent (the current one's number)
  std::uint64_t last_sync_us_ = 0;
  std::uint64_t last_targets_us_ = 0;
  std::uint8_t feedback_ = 0;
  bool cycle_done_ = true;          ///< the current SYNC's cycle has run (or no SYNC yet)
  std::uint32_t missing_in_row_ = 0;
  canopen::DriveFeedback drive_fb_[canopen::kWheelCount];
  canopen::LocalizationState loc_;
  std::int16_t theta_bam_ = 0;
  bool running_ = false;            ///< k0 found
  std::uint64_t k0_sync_ = 0;
};

}  // namespace skid::app
