#include "emu/drive_emulator.hpp"

#include <cmath>

#include "canopen/301/cob_id.hpp"
#include "canopen/301/emcy.hpp"
#include "canopen/robot_bus_layout.hpp"

namespace skid::emu {

using canopen::OdAccess;
namespace od = canopen::od;

const char* to_string(TorqueOffReason r) {
  switch (r) {
    case TorqueOffReason::kMasterHeartbeatLost: return "master heartbeat lost (EMCY 0x8130)";
    case TorqueOffReason::kTargetDeadline: return "target RPDO deadline expired (EMCY 0x8250)";
    case TorqueOffReason::kControlword: return "controlword from the master";
    case TorqueOffReason::kNmt: return "NMT stop or reset";
    case TorqueOffReason::kFault: return "drive fault";
  }
  return "?";
}

DriveEmulator::DriveEmulator(std::uint8_t node, double rated_torque_nm, const DriveEmulatorOptions& options)
    : CanopenSlave(node), rated_nm_(rated_torque_nm), options_(options) {
  events_.reserve(16);  // a run records one or two; the emulated robot's cycles then allocate nothing
  reset_dictionary();
  on_reset();
}

void DriveEmulator::build_dictionary(std::vector<canopen::OdEntry>& e) {
  const std::uint32_t rated_mnm = static_cast<std::uint32_t>(std::llround(rated_nm_ * 1000.0));
  add_communication_entries(e);
  e.push_back({od::kAbortConnectionOption, 0, 2, OdAccess::kReadWrite, false,
               static_cast<std::uint16_t>(canopen::abort_connection::kFaultSignal)});
  e.push_back({od::kControlword, 0, 2, OdAccess::kReadWrite, true, 0});
  e.push_back({od::kStatusword, 0, 2, OdAccess::kReadOnly, true, 0});
  e.push_back({od::kQuickStopOption, 0, 2, OdAccess::kReadWrite, false, 2});  // quick stop ramp, then switch on disabled
  e.push_back({od::kModesOfOperation, 0, 1, OdAccess::kReadWrite, false, 0});
  e.push_back({od::kModesOfOperationDisplay, 0, 1, OdAccess::kReadOnly, false, 0});
  e.push_back({od::kPositionActual, 0, 4, OdAccess::kReadOnly, true, 0});
  e.push_back({od::kVelocityActual, 0, 4, OdAccess::kReadOnly, true, 0});
  e.push_back({od::kTargetTorque, 0, 2, OdAccess::kReadWrite, true, 0});
  e.push_back({od::kMaxTorque, 0, 2, OdAccess::kReadWrite, false, 1000});
  e.push_back({od::kRatedTorque, 0, 4, OdAccess::kReadOnly, false, rated_mnm});
  e.push_back({od::kTorqueActual, 0, 2, OdAccess::kReadOnly, true, 0});
  for (int n = 1; n <= kPdos; ++n) {
    add_pdo_entries(e, false, n, canopen::default_rpdo_cob_id(n, node()));
    add_pdo_entries(e, true, n, canopen::default_tpdo_cob_id(n, node()));
  }
}

void DriveEmulator::update_statusword() {
  set(statusword_, device_.statusword());
}

void DriveEmulator::on_reset() {
  device_.reset();
  device_.power_up_complete();
  update_statusword();
}

void DriveEmulator::note_torque(bool was_on, TorqueOffReason reason, std::uint64_t deadline_us, std::int16_t option) {
  update_statusword();
  if (!was_on || operation_enabled()) return;
  TorqueOffEvent ev;
  ev.time_us = time_us();
  ev.deadline_us = deadline_us;
  ev.reason = reason;
  ev.state = device_.state();
  ev.abort_option = option;
  ev.master_heartbeat_seen = consumer_armed();
  ev.last_master_heartbeat_us = consumer_last_us();
  events_.push_back(ev);
}

void DriveEmulator::on_rpdo(int n) {
  // RPDO1 carries the controlword (docs/can-protocol.md); every reception is a command.
  if (n == canopen::kDriveControlwordRpdo) {
    const bool was_on = operation_enabled();
    device_.on_controlword(static_cast<std::uint16_t>(get(controlword_)));
    note_torque(was_on, TorqueOffReason::kControlword, time_us());
  }
  update_statusword();
  set(modes_display_, get(modes_));
}

void DriveEmulator::on_nmt(canopen::NmtState state) {
  // operation_enabled() already reads the new NMT state: a drive that was enabled has just lost its torque.
  if (state == canopen::NmtState::kOperational) return;
  if (device_.operation_enabled()) {
    TorqueOffEvent ev;
    ev.time_us = ev.deadline_us = time_us();
    ev.reason = TorqueOffReason::kNmt;
    ev.state = device_.state();
    ev.master_heartbeat_seen = consumer_armed();
    ev.last_master_heartbeat_us = consumer_last_us();
    events_.push_back(ev);
  }
}

void DriveEmulator::on_connection_lost(ConnectionLoss why, std::uint64_t deadline_us, canopen::FrameSink& /*sink*/) {
  const bool was_on = operation_enabled();
  const auto option = static_cast<std::int16_t>(od().get(od::kAbortConnectionOption, 0));
  switch (option) {
    case canopen::abort_connection::kFaultSignal:
      device_.raise_fault();
      device_.fault_reaction_complete();
      device_.set_fault_present(false);  // a fault reset clears it once the master is back
      break;
    case canopen::abort_connection::kDisableVoltage:
      device_.on_controlword(canopen::controlword_of(canopen::Cia402Command::kDisableVoltage));
      break;
    case canopen::abort_connection::kQuickStop:
      device_.on_controlword(canopen::controlword_of(canopen::Cia402Command::kQuickStop));
      break;
    default:
      break;  // 0 (no action) and manufacturer-specific codes: nothing
  }
  note_torque(was_on,
              why == ConnectionLoss::kHeartbeat ? TorqueOffReason::kMasterHeartbeatLost : TorqueOffReason::kTargetDeadline,
              deadline_us, option);
}

void DriveEmulator::cycle(std::uint64_t now_us) {
  set_time(now_us > time_us() ? now_us : time_us());
  if (device_.state() != canopen::Cia402State::kQuickStopActive) return;
  const auto code = static_cast<std::int16_t>(od().get(od::kQuickStopOption, 0));
  device_.set_quick_stop_stays_active(code >= 5 && code <= 8);
  device_.quick_stop_complete();  // the torque demand is zero already: the stop has finished
  update_statusword();
}

bool DriveEmulator::operation_enabled() const {
  return nmt() == canopen::NmtState::kOperational && device_.operation_enabled() &&
         static_cast<std::int8_t>(get(modes_)) == od::kModeCyclicSynchronousTorque;
}

double DriveEmulator::torque_target_nm() const {
  if (!operation_enabled()) return 0.0;
  const auto target = static_cast<std::int16_t>(get(target_torque_));
  const double limit = static_cast<double>(get(max_torque_) & 0xFFFFu);
  const double permille = std::fmax(-limit, std::fmin(limit, static_cast<double>(target)));
  return permille * canopen::scale::kTorquePerPermille * rated_nm_;
}

void DriveEmulator::set_actual(double torque_nm, double velocity_radps, double position_rad) {
  bool sat = false;
  update_statusword();
  set(torque_actual_, static_cast<std::uint16_t>(canopen::torque_to_permille(torque_nm, rated_nm_, &sat)));
  set(velocity_actual_,
           static_cast<std::uint32_t>(canopen::quantize_i32(velocity_radps, canopen::scale::kWheelVelocityRadps, &sat)));
  set(position_actual_,
           static_cast<std::uint32_t>(canopen::quantize_i32(position_rad, canopen::scale::kWheelPositionRad, &sat)));
}

void DriveEmulator::raise_fault(std::uint16_t error_code, canopen::FrameSink& sink) {
  const bool was_on = operation_enabled();
  device_.raise_fault();
  device_.fault_reaction_complete();
  device_.set_fault_present(true);
  note_torque(was_on, TorqueOffReason::kFault, time_us());
  canopen::EmcyMessage m;
  m.node = node();
  m.error_code = error_code;
  m.error_register = 0x01;  // generic error
  sink.send(canopen::encode_emcy(m), hal::kNoTxDeadline);
}

}  // namespace skid::emu
