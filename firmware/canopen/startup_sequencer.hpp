// The master's start-up sequence, pure logic with fixed capacity:
//   1. NMT reset communication (all nodes) and wait for the boot-up of every node
//      (timeout -> error naming the node);
//   2. SDO configuration of each drive (build_drive_script) and of the localization node
//      (build_localization_script); any abort or timeout -> error naming node, object, abort code;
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

struct StartupConfig {
  RobotBusLayout layout;
  std::uint64_t boot_up_timeout_us = 2000000;
  std::uint64_t sdo_timeout_us = 100000;
  std::uint64_t enable_timeout_us = 1000000;
  std::uint64_t controlword_retry_us = 100000;
  std::uint16_t max_torque_permille = 1000;  ///< 0x6072, per mille of the rated torque

  config::ConfigError check() const;
};

inline constexpr std::size_t kStartupScriptCapacity = 40;

/// The SDO writes/reads that configure drive `wheel`, in order (see docs/can-protocol.md):
/// 0x6060 = 10, 0x1017, 0x6072, read 0x6076, then RPDO1 (controlword), RPDO2 (targets), TPDO1,
/// TPDO2, each as: COB-ID with bit 31 set, mapping count 0, entries, count, transmission type
/// (and SYNC start value), COB-ID without bit 31. Returns false if the script overflowed.
bool build_drive_script(const StartupConfig& config, int wheel, SdoScriptBase& script);
/// 0x1017, TPDO1 (X, Y) and TPDO2 (theta, vx, vy, omega), both synchronous type 1.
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
  const Cia402Master& drive(int wheel) const { return drive_[wheel]; }

 private:
  void fail(const StartupError& e);
  void configure_node(int n, std::uint64_t now_us, FrameSink& sink);  // n: 0..3 drives, 4 localization
  void after_script(std::uint64_t now_us, FrameSink& sink);
  std::uint8_t node_of_index(int n) const;

  StartupConfig config_;
  StartupProgress progress_;
  StartupError error_;
  SdoClient client_;
  SdoScriptRunner runner_;
  SdoScript<kStartupScriptCapacity> script_;
  Cia402Master drive_[kWheelCount];
  double rated_torque_nm_[kWheelCount] = {0, 0, 0, 0};
  bool booted_[kWheelCount + 1] = {false, false, false, false, false};
  int configuring_ = 0;
  std::uint64_t phase_start_us_ = 0;
};

}  // namespace skid::canopen
