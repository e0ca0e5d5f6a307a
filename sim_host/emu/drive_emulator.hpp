// An emulated CiA 402 drive in cyclic synchronous torque mode, as the firmware's start-up configures it
// (docs/can-protocol.md): NMT slave with boot-up and heartbeat, SDO server over the objects the start-up
// writes and reads (0x6060, 0x1017, 0x6072, 0x6076 = the motor model's rated torque, 0x1016, 0x6007, 0x1006,
// 0x1007, 0x1019, the PDO objects with the CiA 301 rules), the CiA 402 device state machine driven by the
// controlword RPDO1, the torque target 0x6071 from the shared RPDO2 or its own (event-driven or latched at
// SYNC, RpdoSyncLatch) clamped by 0x6072, and TPDO1/TPDO2 on SYNC with the actual values the robot emulator
// sets.
//
// Loss of the master (CanopenSlave's heartbeat consumer and target RPDO deadline) applies the abort connection
// option 0x6007 (power-on value 1, fault; the firmware writes 3): 0 nothing, 1 fault (transitions 13, 14),
// 2 disable voltage, 3 quick stop. Quick stop in cyclic synchronous torque mode: the torque demand goes to
// zero at once (the torque ramp 0x6087 is not modelled), and the stop is complete at the drive's next cycle
// (the next SYNC, or the next timer check when no SYNC comes): with the quick stop option code 0x605A 1..3
// (power-on 2) the drive then goes to switch on disabled (transition 12), with 5..8 it stays in quick stop
// active and sets statusword bit 10 (target reached). Every time the torque goes from applied to off the
// drive records when and why (torque_events()).
#pragma once

#include <cstdint>
#include <vector>

#include "canopen/402/cia402.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "emu/canopen_slave.hpp"

namespace skid::emu {

struct DriveEmulatorOptions {
  bool dummy_mapping = true;  ///< false: dummy entries in a PDO mapping are refused (abort 0x06040041)
};

/// Why a drive stopped applying torque.
enum class TorqueOffReason : std::uint8_t {
  kMasterHeartbeatLost,  ///< the heartbeat consumer of the master expired (EMCY 0x8130), then 0x6007
  kTargetDeadline,       ///< the target RPDO's deadline expired (EMCY 0x8250), then 0x6007
  kControlword,          ///< a controlword from the master (quick stop, disable voltage, shutdown, ...)
  kNmt,                  ///< NMT stop or reset
  kFault,                ///< a drive fault (divergence of the plant)
};
const char* to_string(TorqueOffReason r);

struct TorqueOffEvent {
  std::uint64_t time_us = 0;      ///< node time the torque went off (when the drive noticed)
  std::uint64_t deadline_us = 0;  ///< the timer's expiry (master lost), else time_us
  TorqueOffReason reason = TorqueOffReason::kControlword;
  canopen::Cia402State state = canopen::Cia402State::kUnknown;  ///< the state right after
  std::int16_t abort_option = 0;  ///< 0x6007 when the master was lost
  std::uint64_t last_master_heartbeat_us = 0;  ///< node time of the master's last heartbeat (consumer armed)
  bool master_heartbeat_seen = false;
};

class DriveEmulator final : public CanopenSlave {
 public:
  DriveEmulator(std::uint8_t node, double rated_torque_nm, const DriveEmulatorOptions& options = {});

  /// The torque the drive delivers as its target [N m]: 0x6071 clamped by 0x6072 while operation is
  /// enabled and the node operational, else 0 (torque off).
  double torque_target_nm() const;
  bool operation_enabled() const;
  const canopen::Cia402Device& device() const { return device_; }
  double rated_torque_nm() const { return rated_nm_; }

  /// Actual values reported in the next TPDOs.
  void set_actual(double torque_nm, double velocity_radps, double position_rad);
  /// A drive fault (transition 13, 14): EMCY with error_code, statusword shows fault.
  void raise_fault(std::uint16_t error_code, canopen::FrameSink& sink);
  /// One cycle of the drive at node time now_us (every SYNC, and every timer check): a quick stop in progress
  /// completes.
  void cycle(std::uint64_t now_us);

  const std::vector<TorqueOffEvent>& torque_events() const { return events_; }

 protected:
  void build_dictionary(std::vector<canopen::OdEntry>& e) override;
  void on_reset() override;
  void on_rpdo(int n) override;
  void on_nmt(canopen::NmtState state) override;
  void on_connection_lost(ConnectionLoss why, std::uint64_t deadline_us, canopen::FrameSink& sink) override;
  bool accepts_dummy_mapping() const override { return options_.dummy_mapping; }

 private:
  /// Records a torque-off event when the torque was on before a change (was_on) and is off now.
  void note_torque(bool was_on, TorqueOffReason reason, std::uint64_t deadline_us, std::int16_t option = 0);
  void update_statusword();

  // the objects of every cycle
  Object controlword_{canopen::od::kControlword, 0};
  Object statusword_{canopen::od::kStatusword, 0};
  Object modes_{canopen::od::kModesOfOperation, 0};
  Object modes_display_{canopen::od::kModesOfOperationDisplay, 0};
  Object target_torque_{canopen::od::kTargetTorque, 0};
  Object max_torque_{canopen::od::kMaxTorque, 0};
  Object torque_actual_{canopen::od::kTorqueActual, 0};
  Object velocity_actual_{canopen::od::kVelocityActual, 0};
  Object position_actual_{canopen::od::kPositionActual, 0};
  double rated_nm_;
  DriveEmulatorOptions options_;
  canopen::Cia402Device device_;
  std::vector<TorqueOffEvent> events_;
};

}  // namespace skid::emu
