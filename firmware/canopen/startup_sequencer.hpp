// The master's start-up sequence, pure logic with fixed capacity:
//   1. NMT reset communication (all nodes) and wait for the boot-up of every node
//      (timeout -> error naming the node);
//   2. per drive: read the rated torque 0x6076 first, compute the torque limit 0x6072 from it and the
//      intended peak torque (checked against UNSIGNED16), then the SDO configuration (build_drive_script):
//      mode, heartbeats (the drive's producer 0x1017, its consumer 0x1016 of the master's heartbeat), the
//      abort connection option 0x6007, the SYNC objects 0x1006 / 0x1019 / 0x1007, the PDOs with the target
//      RPDO's deadline (event timer); then the localization node (build_localization_script). An optional
//      object the node lacks (abort 0x06020000 / 0x06090011) is skipped and recorded (skipped()); a
//      required one fails naming the object; any other abort or a timeout (after the retries) fails naming
//      node, object, abort code. A drive that refuses a dummy entry in the shared target RPDO gets its own
//      target RPDO instead (0x300 + node, own_target_mask()), and its script goes on from that PDO;
//   3. NMT start (all nodes);
//   4. CiA 402 enable sequence of every drive (shutdown, switch on, enable operation, with fault
//      reset if a drive is in fault), driven by the statusword in the drives' TPDO1, which they send
//      on SYNC: from this phase on sync_required() is true and the control node must run its SYNC
//      producer; timeout -> error naming the drive and its state;
//   5. operational.
#pragma once

#include <cstddef>
#include <cstdint>

#include "canopen/301/sdo_client.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "config/config_error.hpp"

namespace skid::canopen {

/// 0x6072 when the torque is limited by the wire only: the INTEGER16 range of 0x6071 in per mille.
inline constexpr std::uint16_t kMaxTorqueWireOnly = 32767;

struct StartupConfig {
  RobotBusLayout layout;
  std::uint64_t boot_up_timeout_us = 2000000;
  std::uint64_t sdo_timeout_us = 100000;
  std::uint8_t sdo_retries = 2;  ///< an SDO request that timed out is sent again up to this many times
  std::uint64_t enable_timeout_us = 1000000;
  std::uint64_t controlword_retry_us = 100000;
  /// The intended peak torque of every drive [N m]: 0x6072 = round(1000 peak / rated), rated from the drive's
  /// 0x6076, which must fit UNSIGNED16 and be at least 1. 0: 0x6072 = kMaxTorqueWireOnly (no limit but the
  /// wire's).
  double peak_torque_nm = 0.0;
  std::uint32_t period_us = 2000;  ///< the SYNC period: 0x1006 of every node, and the SYNC window 0x1007
  std::int16_t abort_connection_option = abort_connection::kQuickStop;  ///< 0x6007 of every drive
  /// The deadline of each drive's target RPDO (its event timer, CiA 301 deadline monitoring) [ms]; 0: not
  /// written.
  std::uint16_t target_deadline_ms = 0;

  config::ConfigError check() const;
};

inline constexpr std::size_t kStartupScriptCapacity = 48;
inline constexpr std::size_t kMaxSkippedObjects = 24;

/// 0x6072 for a drive of rated torque `rated_nm` (from 0x6076): round(1000 peak / rated) when peak > 0, else
/// kMaxTorqueWireOnly. The result is not range-checked here (it may exceed UNSIGNED16): see StartupSequencer.
std::uint32_t max_torque_permille(double peak_torque_nm, double rated_nm);

/// The SDO writes that configure drive `wheel`, in order (docs/can-protocol.md), after its 0x6076 was read:
/// 0x6060 = 10, 0x1017, 0x6072 = max_torque (per mille), 0x1016:1 (the master's heartbeat), 0x6007,
/// 0x1006 = 0, 0x1019, 0x1006 = T, 0x1007 = T (the last four optional), then RPDO1 (controlword), the
/// target RPDO (RPDO2: the shared frame with dummy entries, or with own_target its own frame 0x300 + node),
/// TPDO1, TPDO2, each as: COB-ID with bit 31 set, mapping count 0, entries, count, transmission type (and
/// SYNC start value, or the target RPDO's event timer, optional), COB-ID without bit 31. False if the script
/// overflowed or a value does not fit its object (the script says which).
bool build_drive_script(const StartupConfig& config, int wheel, std::uint32_t max_torque, bool own_target,
                        SdoScriptBase& script);
/// 0x1017, the SYNC objects (optional), TPDO1 (X, Y) and TPDO2 (theta, vx, vy, omega), both synchronous type 1.
bool build_localization_script(const StartupConfig& config, SdoScriptBase& script);

enum class StartupPhase : std::uint8_t {
  kIdle = 0,
  kWaitBootUp,
  kConfigure,   ///< progress().node is the node being configured
  kEnableDrives,
  kOperational,
  kFailed,
};

enum class StartupErrorKind : std::uint8_t {
  kNone = 0,
  kBootUpTimeout,   ///< node never sent its boot-up
  kSdoFailed,       ///< node, index, sub, sdo_status, abort_code
  kRatedTorqueZero, ///< 0x6076 read as 0
  kEnableTimeout,   ///< node, drive_state
  kInvalidConfig,
  kScriptOverflow,  ///< node: its SDO script does not fit kStartupScriptCapacity (nothing is sent to it)
  kObjectMissing,   ///< node, index, sub, abort_code: a required object the node does not have
  kMaxTorqueRange,  ///< node, value: 0x6072 computed from its 0x6076 does not fit UNSIGNED16 (or is 0)
  kValueOutOfRange, ///< node, index, sub, value: a configured value does not fit its object's type
};

const char* to_string(StartupPhase p);
const char* to_string(StartupErrorKind k);

struct StartupError {
  StartupErrorKind kind = StartupErrorKind::kNone;
  std::uint8_t node = 0;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  SdoStatus sdo_status = SdoStatus::kPending;
  SdoAbortCode abort_code = 0;
  Cia402State drive_state = Cia402State::kUnknown;
  std::uint32_t value = 0;  ///< kMaxTorqueRange, kValueOutOfRange: the value that does not fit
};

/// An optional object a node does not have, skipped by the start-up.
struct SkippedObject {
  std::uint8_t node = 0;
  std::uint16_t index = 0;
  std::uint8_t sub = 0;
  SdoAbortCode abort_code = 0;
};

struct StartupProgress {
  StartupPhase phase = StartupPhase::kIdle;
  std::uint8_t node = 0;        ///< node being waited for / configured
  std::size_t step = 0;         ///< SDO request in progress within the node's script
  std::size_t steps = 0;        ///< length of the node's script
  std::uint8_t nodes_done = 0;  ///< nodes configured / drives enabled
};

class StartupSequencer {
 public:
  explicit StartupSequencer(const StartupConfig& config);

  /// Sends NMT reset communication to all nodes and waits for the boot-ups.
  void start(std::uint64_t now_us, FrameSink& sink);
  /// Feeds every received frame (a drive's TPDO1 is decoded and passed to on_drive_statusword()).
  void on_frame(const hal::CanFrame& frame, std::uint64_t now_us, FrameSink& sink);
  /// The statusword of drive `wheel` from its TPDO1, for a caller that has decoded the frame already
  /// (the control node): the same as on_frame() with that frame. Used from the enable phase on.
  void on_drive_statusword(int wheel, std::uint16_t statusword, std::uint64_t now_us, FrameSink& sink);
  /// Timeouts; call at least once per control period.
  void process(std::uint64_t now_us, FrameSink& sink);

  StartupPhase phase() const { return progress_.phase; }
  const StartupProgress& progress() const { return progress_; }
  const StartupError& error() const { return error_; }
  bool operational() const { return progress_.phase == StartupPhase::kOperational; }
  bool failed() const { return progress_.phase == StartupPhase::kFailed; }
  /// The drives report their statusword on SYNC: the control node must send SYNC from now on.
  bool sync_required() const {
    return progress_.phase == StartupPhase::kEnableDrives || progress_.phase == StartupPhase::kOperational;
  }
  /// Rated torque read from 0x6076 (N m), 0 before.
  double rated_torque_nm(int wheel) const { return rated_torque_nm_[wheel]; }
  /// 0x6072 as written to drive `wheel` (per mille of its rated torque), 0 before.
  std::uint16_t max_torque_permille(int wheel) const { return max_torque_permille_[wheel]; }
  /// The drive's torque limit [N m]: 0x6072 x 0x6076 / 1000 (0 before its configuration).
  double torque_limit_nm(int wheel) const {
    return static_cast<double>(max_torque_permille_[wheel]) * 1e-3 * rated_torque_nm_[wheel];
  }
  /// Bit w: drive `wheel` w takes its own target RPDO (0x300 + node) because it refused the dummy mapping.
  std::uint8_t own_target_mask() const { return own_target_mask_; }
  /// Optional objects the nodes lack, in the order met (at most kMaxSkippedObjects are kept).
  const SkippedObject* skipped() const { return skipped_; }
  std::size_t skipped_count() const { return skipped_count_; }
  /// SDO requests sent again after a timeout.
  std::uint32_t sdo_retries_used() const { return runner_.retries_used(); }
  /// Late SDO answers dropped (their transfer had timed out).
  std::uint32_t sdo_late_responses() const { return client_.late_responses(); }
  const Cia402Master& drive(int wheel) const { return drive_[wheel]; }

 private:
  void fail(const StartupError& e);
  /// A script that could not be built: a value out of its object's range, or no room.
  void fail_script();
  void configure_node(int n, std::uint64_t now_us, FrameSink& sink);  // n: 0..3 drives, 4 localization
  void configure_drive_main(std::uint64_t now_us, FrameSink& sink, std::size_t first);
  void after_script(std::uint64_t now_us, FrameSink& sink);
  bool try_own_target(const SdoResult& failed, std::uint64_t now_us, FrameSink& sink);
  void collect_skipped(std::size_t from, std::size_t to);
  void node_done(std::uint64_t now_us, FrameSink& sink);
  std::uint8_t node_of_index(int n) const;

  StartupConfig config_;
  StartupProgress progress_;
  StartupError error_;
  SdoClient client_;
  SdoScriptRunner runner_;
  SdoScript<kStartupScriptCapacity> script_;
  Cia402Master drive_[kWheelCount];
  double rated_torque_nm_[kWheelCount] = {0, 0, 0, 0};
  std::uint16_t max_torque_permille_[kWheelCount] = {0, 0, 0, 0};
  std::uint8_t own_target_mask_ = 0;
  SkippedObject skipped_[kMaxSkippedObjects] = {};
  std::size_t skipped_count_ = 0;
  bool booted_[kWheelCount + 1] = {false, false, false, false, false};
  int configuring_ = 0;
  bool reading_rated_ = false;  ///< the drive's first script (0x6076) is running
  std::size_t script_first_ = 0;  ///< where the current run of script_ started
  std::uint64_t phase_start_us_ = 0;
};

}  // namespace skid::canopen
