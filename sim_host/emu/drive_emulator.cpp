#include "emu/drive_emulator.hpp"

#include <cmath>

#include "canopen/301/cob_id.hpp"
#include "canopen/301/emcy.hpp"
#include "canopen/robot_bus_layout.hpp"

namespace skid::emu {

using canopen::OdAccess;
namespace od = canopen::od;

DriveEmulator::DriveEmulator(std::uint8_t node, double rated_torque_nm) : CanopenSlave(node), rated_nm_(rated_torque_nm) {
  reset_dictionary();
  on_reset();
}

void DriveEmulator::build_dictionary(std::vector<canopen::OdEntry>& e) {
  const std::uint32_t rated_mnm = static_cast<std::uint32_t>(std::llround(rated_nm_ * 1000.0));
  e.push_back({od::kHeartbeatProducer, 0, 2, OdAccess::kReadWrite, false, 0});
  e.push_back({od::kControlword, 0, 2, OdAccess::kReadWrite, true, 0});
  e.push_back({od::kStatusword, 0, 2, OdAccess::kReadOnly, true, 0});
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

void DriveEmulator::on_reset() {
  device_.reset();
  device_.power_up_complete();
  od().set(od::kStatusword, 0, device_.statusword());
}

void DriveEmulator::on_rpdo(int n) {
  // RPDO1 carries the controlword (docs/can-protocol.md); every reception is a command.
  if (n == canopen::kDriveControlwordRpdo)
    device_.on_controlword(static_cast<std::uint16_t>(od().get(od::kControlword, 0)));
  od().set(od::kStatusword, 0, device_.statusword());
  od().set(od::kModesOfOperationDisplay, 0, od().get(od::kModesOfOperation, 0));
}

bool DriveEmulator::operation_enabled() const {
  return nmt() == canopen::NmtState::kOperational && device_.operation_enabled() &&
         static_cast<std::int8_t>(od().get(od::kModesOfOperation, 0)) == od::kModeCyclicSynchronousTorque;
}

double DriveEmulator::torque_target_nm() const {
  if (!operation_enabled()) return 0.0;
  const auto target = static_cast<std::int16_t>(od().get(od::kTargetTorque, 0));
  const double limit = static_cast<double>(od().get(od::kMaxTorque, 0) & 0xFFFFu);
  const double permille = std::fmax(-limit, std::fmin(limit, static_cast<double>(target)));
  return permille * canopen::scale::kTorquePerPermille * rated_nm_;
}

void DriveEmulator::set_actual(double torque_nm, double velocity_radps, double position_rad) {
  bool sat = false;
  od().set(od::kStatusword, 0, device_.statusword());
  od().set(od::kTorqueActual, 0, static_cast<std::uint16_t>(canopen::torque_to_permille(torque_nm, rated_nm_, &sat)));
  od().set(od::kVelocityActual, 0,
           static_cast<std::uint32_t>(canopen::quantize_i32(velocity_radps, canopen::scale::kWheelVelocityRadps, &sat)));
  od().set(od::kPositionActual, 0,
           static_cast<std::uint32_t>(canopen::quantize_i32(position_rad, canopen::scale::kWheelPositionRad, &sat)));
}

void DriveEmulator::raise_fault(std::uint16_t error_code, canopen::FrameSink& sink) {
  device_.raise_fault();
  device_.fault_reaction_complete();
  device_.set_fault_present(true);
  od().set(od::kStatusword, 0, device_.statusword());
  canopen::EmcyMessage m;
  m.node = node();
  m.error_code = error_code;
  m.error_register = 0x01;  // generic error
  sink.send(canopen::encode_emcy(m), hal::kNoTxDeadline);
}

}  // namespace skid::emu
