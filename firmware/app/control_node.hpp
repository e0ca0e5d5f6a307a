// The firmware's control node: the application logic between the CAN bus and the controller, with no
// OS, heap or exceptions. Frames come in through on_frame(), time through on_time(); frames go out
// through a canopen::FrameSink. The node
//   - runs the start-up (canopen::StartupSequencer: NMT reset, boot-ups, SDO configuration, NMT start,
//     CiA 402 enable) and, from the enable phase on, the SYNC producer (period T); from start() on it
//     produces the master's heartbeat (0x700 + master node, every master_heartbeat_ms), which the drives
//     watch (0x1016) to stop on their own when the master goes silent;
//   - assembles each cycle's feedback: the four drive TPDO1 (statusword, torque, velocity) and the
//     localization TPDO1/2 (X, Y, theta, vx, vy, omega) that answer the current SYNC; theta is unwrapped;
//   - on complete feedback of SYNC k (k counted from the run start, the first SYNC at which all four
//     drives report operation enabled, docs/timing.md): reference = trajectory.sample(t_k), t_k = k T,
//     with the reference time governor (control/reference_governor.hpp, when enabled) the reference is
//     p_r(s) time-scaled instead; u = controller.step(ref, measured, T, actuation of the previous cycle),
//     u allocated to the four wheel torques within the envelope at the drives' reported wheel speeds and
//     each drive's 0x6072 (control/wheel_allocation.hpp, eq. 9), encoded in the shared target RPDO 0x200 (and
//     in the own target RPDO 0x300 + node of a drive without dummy mapping) and sent with the next SYNC's due
//     time as its transmit deadline (the targets are stale after it); the SYNC's own deadline is the grid
//     time after it (canopen::SyncProducer); start-up and stop frames have none;
//   - leaves every decision about faults to its supervisor (app/supervisor.hpp): it reports what it detects
//     (EMCY of any length, heartbeat timeout, boot-up or state change of a node, a drive leaving operation
//     enabled, missing feedback, SYNC periods the loop skipped, refused targets, bus-off and error-passive,
//     the controller's status, the start-up's errors) and carries out the stop the supervisor decides
//     (app/stop_sequence.hpp): zero torque targets, the drive command, the drives' confirmation (SYNC keeps
//     running so that they report), NMT stop;
//   - after `cycles` periods logs the final state (controller evaluated, not stepped) and stops the robot
//     with a controlled stop, as it does on request_stop() (the signal handlers of skid-fw), logging the
//     final state at the next complete feedback. A controlled stop of a running robot first brakes it: at
//     every complete feedback the braking demand of control/braking.hpp, allocated like u, until standstill
//     (or the deceleration bound), then the drive command and the wait as for a quick stop.
// Lock-step hosts advance simulated time only while awaiting() is false (docs/timing.md).
//
// Scalar type: the node works in double (the bus codecs of canopen/robot_bus_layout.hpp are double);
// the controller interface is TrackingController<double>.
#pragma once

#include <cstddef>
#include <cstdint>

#include "app/fault.hpp"
#include "app/stop_sequence.hpp"
#include "app/supervisor.hpp"
#include "canopen/301/emcy.hpp"
#include "canopen/301/heartbeat_consumer.hpp"
#include "canopen/301/heartbeat_producer.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "canopen/startup_sequencer.hpp"
#include "config/config_error.hpp"
#include "control/actuation.hpp"
#include "control/braking.hpp"
#include "control/reference_governor.hpp"
#include "control/tracking_controller.hpp"
#include "control/wheel_allocation.hpp"
#include "hal/can_bus.hpp"
#include "hal/can_filter.hpp"
#include "model/input_map.hpp"
#include "model/motor_envelope.hpp"
#include "model/vehicle_params.hpp"
#include "trajectory/any_trajectory.hpp"

namespace skid::app {

struct ControlNodeConfig {
  canopen::StartupConfig startup;  ///< layout (node IDs, actuation delay), timeouts, 0x6072, the drives' objects
  std::uint32_t period_us = 2000;  ///< T, the SYNC period (0x1006)
  std::uint64_t cycles = 0;        ///< run length K in periods: cycles 0..K-1 control, K logs and stops
  /// Real-time: the cycle's feedback is late when it completes more than this after the SYNC.
  std::uint32_t feedback_deadline_us = 1000;
  std::uint32_t max_missing_cycles = 3;  ///< consecutive cycles without complete feedback -> failed
  /// The tracking error |z - p_r| (z of section 2.2, p_r the reference the controller was given: the governed
  /// p_r(s) with the governor on) beyond max_tracking_error_m for tracking_error_cycles in a row, or the
  /// allocation limiting u for saturation_cycles in a row, is a fault (a controlled stop); 0 cycles: off.
  double max_tracking_error_m = 1.0;
  std::uint32_t tracking_error_cycles = 0;
  std::uint32_t saturation_cycles = 0;
  /// The envelope the allocation plans within (besides 0x6072); disabled by default: 0x6072 only.
  model::MotorEnvelope<double> motor = disabled_motor();
  control::AllocationConfig<double> allocation{};  ///< the priority when u_d lies outside the envelope
  /// The reference time governor; off by default (the robot configuration turns it on, app/robot_config.hpp).
  control::GovernorConfig<double> governor = disabled_governor();
  control::GovernorEnvelope<double> governor_envelope{};  ///< what its feed-forward cap knows of the vehicle
  /// The stop: how long the node waits for the drives to report that they stopped before NMT stop.
  std::uint64_t stop_timeout_us = 500000;
  /// A controlled stop of a running robot brakes within these limits (control/braking.hpp) ...
  control::BrakingLimits<double> braking{};
  /// ... for at most this long, then the drive command follows as for a quick stop.
  std::uint64_t decel_timeout_us = 3000000;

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

/// kStopping: the stop sequence runs (SYNC goes on, the drives report); kStopped: stopped on request.
enum class NodePhase : std::uint8_t { kIdle = 0, kStartup, kRunning, kFinished, kFailed, kStopping, kStopped };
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
  bool stop = false;              ///< final record of a run stopped before its end (request_stop())
  double tracking_error_m = 0.0;  ///< |z - p_r| of the measured state against ref (what the supervisor judges)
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
  std::uint64_t short_emcy = 0;        ///< of emcy: frames shorter than 8 bytes
  std::uint64_t sync_skipped = 0;      ///< SYNC periods the loop was too late for (SyncProducer::missed())
  std::uint64_t master_heartbeats = 0; ///< heartbeats the master produced
  std::uint64_t braking_cycles = 0;    ///< cycles of a controlled stop's deceleration (braking targets sent)
  std::uint64_t localization_no_fix = 0;  ///< pose frames with "no fix" (canopen::kPoseNoFix), not used
};

/// The frames the node consumes, as kernel receive filters: boot-up / heartbeat and EMCY of the five nodes,
/// their SDO responses, the drives' TPDO1 and the localization TPDO1 / TPDO2 (not the drives' position
/// frames: the node does not use them). Returns the number written (at most kReceiveFilterCount).
inline constexpr std::size_t kReceiveFilterCount = 21;
std::size_t receive_filters(const canopen::RobotBusLayout& layout, hal::CanFilter* out, std::size_t capacity);

class ControlNode {
 public:
  static constexpr std::uint64_t kStartupPollUs = 1000;  ///< start-up timeouts are checked every millisecond

  ControlNode(const ControlNodeConfig& config, const model::VehicleParams<double>& vehicle,
              const trajectory::AnyTrajectory<double>& trajectory, control::TrackingController<double>& controller,
              canopen::FrameSink& sink);

  void set_observer(CycleObserver* observer) { observer_ = observer; }
  /// Every supervisor transition and fault report, in order.
  void set_supervisor_observer(SupervisorObserver* observer) { supervisor_.set_observer(observer); }

  /// Starts the start-up sequence (sends NMT reset communication). A node whose supervisor has a latched
  /// fault stays as it is until reset().
  void start(std::uint64_t now_us);
  /// Clears the supervisor's latched faults after a run has ended (kFinished, kFailed, kStopped); false while
  /// active. The next start() begins a new run.
  bool reset(std::uint64_t now_us);
  /// A controlled stop on request (an operator, a signal): while running, the next complete feedback is logged
  /// as the final record and the stop begins; before the run it begins at once. Idempotent.
  void request_stop(std::uint64_t now_us);
  /// The real-time loop sent a SYNC late_us after its grid time, beyond its slack: a warning (kSyncLate).
  void report_sync_late(std::uint64_t late_us, std::uint64_t now_us);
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
  bool active() const {
    return phase_ == NodePhase::kStartup || phase_ == NodePhase::kRunning || phase_ == NodePhase::kStopping;
  }
  /// The decisions: state, the first fault (why kFailed), latches and counts of every code.
  const Supervisor& supervisor() const { return supervisor_; }
  /// The configuration's error when the first fault is kConfigInvalid.
  const config::ConfigError& config_error() const { return config_error_; }
  const StopSequence& stop_sequence() const { return stop_; }
  /// When on_time() must be called next: the next SYNC while SYNC runs, else kStartupPollUs after the last
  /// on_time() (frames do not move it, so that they cannot postpone the start-up timeouts); the master's next
  /// heartbeat when that is earlier.
  std::uint64_t next_deadline_us() const;
  /// True while a response is outstanding (boot-ups, an SDO reply, the current SYNC's feedback): a
  /// lock-step host must deliver frames, not advance time.
  bool awaiting() const;
  /// Lock-step: the robot side has sent all it will send for the SYNC with this counter (app/lockstep_period.hpp).
  /// For the current SYNC, the period's feedback stops being awaited: the next SYNC follows and counts the
  /// cycle as missing, as on the robot when the period ends. For an earlier SYNC (another counter): ignored.
  void end_of_period(std::uint8_t sync_counter);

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
  /// Reports to the supervisor and carries out what it decides (a stop begins or escalates).
  void report(FaultCode code, std::uint8_t node, std::uint32_t detail, std::uint32_t aux, std::uint64_t now_us);
  void report_startup_error(std::uint64_t now_us);
  void report_skipped_objects(std::uint64_t now_us);
  /// After the start-up sequencer ran (on a frame or on the clock): reports what it skipped and a failure, starts
  /// SYNC when it asks for it, tells the supervisor when it is done. False when the start-up failed.
  bool follow_startup(std::uint64_t now_us);
  void on_heartbeat_event(const canopen::HeartbeatEvent& ev, std::uint64_t now_us);
  /// Follows the supervisor: begins the stop sequence when it entered kStopping, escalates it.
  void follow_supervisor(std::uint64_t now_us);
  void step_stop(std::uint64_t now_us);
  void finish_stop(std::uint64_t now_us);
  /// The targets in per mille on the wire: the shared frame and the own frames of the drives that need them.
  /// Returns whether every frame was queued; `shared` (may be null) gets the shared frame.
  bool send_targets(const std::int16_t permille[canopen::kWheelCount], std::uint64_t tx_deadline_us,
                    hal::CanFrame* shared);
  void send_zero_targets(std::uint64_t tx_deadline_us);
  /// (F1, F2) -> the four wheel torques within the envelope at the drives' reported wheel speeds and 0x6072.
  control::Allocation<double> allocate_torques(double F1_n, double F2_nm) const;
  /// The torques in per mille of each drive's rated torque (the target RPDO's unit).
  void to_permille(const control::Allocation<double>& a, std::int16_t permille[canopen::kWheelCount],
                   bool* saturated) const;
  /// One cycle of a controlled stop's deceleration at the current feedback: standstill ends it, otherwise
  /// the braking targets go out with the next SYNC's deadline.
  void brake_step(std::uint64_t now_us);
  /// A localization pose frame (false: not one). With a fix it is the cycle's pose; without (canopen::kPoseNoFix)
  /// it is counted, reported (kLocalizationNoFix, a warning) and not used.
  bool take_pose(const hal::CanFrame& frame, std::uint64_t now_us);
  /// A feedback frame while decelerating (the cycle's feedback is collected as while running).
  void on_braking_feedback(const hal::CanFrame& frame, bool drive_feedback, int wheel,
                           const canopen::DriveFeedback& fb, std::uint64_t now_us);
  std::uint8_t drives_that_may_apply_torque() const;

  /// Every frame of the node and of its services goes out through this port; a frame the sink refuses
  /// is counted in NodeCounters::tx_refused.
  class TxPort final : public canopen::FrameSink {
   public:
    TxPort(canopen::FrameSink& sink, std::uint64_t& refused) : sink_(sink), refused_(refused) {}
    bool send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) override {
      if (sink_.send(frame, tx_deadline_us)) return true;
      ++refused_;
      last_refused_id_ = frame.identifier();
      return false;
    }
    std::uint32_t last_refused_id() const { return last_refused_id_; }

   private:
    canopen::FrameSink& sink_;
    std::uint64_t& refused_;
    std::uint32_t last_refused_id_ = 0;
  };
  /// Reports the frames refused since the last call as one warning (kFrameRefused).
  void report_refused(std::uint64_t now_us);
  std::uint64_t refused_reported_ = 0;

  ControlNodeConfig config_;
  model::VehicleParams<double> vehicle_;
  const trajectory::AnyTrajectory<double>& trajectory_;
  control::TrackingController<double>& controller_;
  CycleObserver* observer_ = nullptr;

  canopen::StartupSequencer startup_;
  canopen::SyncProducer sync_;
  canopen::HeartbeatConsumer<canopen::kWheelCount + 1> heartbeat_;
  canopen::HeartbeatProducer master_heartbeat_;
  canopen::EmcyConsumer<canopen::kWheelCount + 1> emcy_;
  canopen::ThetaUnwrapper theta_;
  control::ReferenceGovernor<double> governor_;
  control::Actuation<double> actuation_;  ///< the previous cycle's allocation, for the controller and the governor
  Supervisor supervisor_;
  StopSequence stop_;

  NodePhase phase_ = NodePhase::kIdle;
  hal::CanBusState bus_state_ = hal::CanBusState::kErrorActive;
  std::uint64_t bus_state_since_us_ = 0;
  config::ConfigError config_error_;
  NodeCounters counters_;
  TxPort tx_;
  std::uint64_t poll_us_ = 0;  ///< the last on_time() (or start()): start-up polls follow it, not the frames

  // per-SYNC feedback
  std::uint64_t sync_number_ = 0;   ///< SYNCs sent (the current one's number)
  std::uint64_t last_sync_us_ = 0;
  std::uint64_t last_targets_us_ = 0;
  std::uint8_t feedback_ = 0;
  bool cycle_done_ = true;          ///< the current SYNC's cycle has run (or no SYNC yet)
  bool period_ended_ = false;       ///< lock-step: the robot side has answered the current SYNC completely
  canopen::DriveFeedback drive_fb_[canopen::kWheelCount];
  canopen::LocalizationState loc_;
  std::int16_t theta_bam_ = 0;
  bool running_ = false;            ///< k0 found
  std::uint64_t k0_sync_ = 0;
  bool stop_requested_ = false;
  bool network_started_ = false;    ///< NMT start sent: the master's heartbeat reports operational
  bool heartbeat_on_ = false;       ///< the master's heartbeat is produced (from a valid start() on)
  std::uint64_t sync_missed_seen_ = 0;  ///< SyncProducer::missed() already reported
  std::size_t skipped_reported_ = 0;    ///< start-up skipped objects already reported
  std::uint16_t last_sw_[canopen::kWheelCount] = {0, 0, 0, 0};  ///< the last statusword of each drive
  std::uint8_t sw_seen_ = 0;        ///< bit w: a statusword of drive w was received
  std::uint8_t heard_prev_ = 0;     ///< drive feedback bits received in the previous SYNC period
};

}  // namespace skid::app
