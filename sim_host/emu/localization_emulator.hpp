// The emulated localization node: NMT slave, heartbeat, SDO server over its PDO objects, and TPDO1
// (X, Y: 0x2000:1,2) / TPDO2 (theta, vx, vy, omega: 0x2001:1..4) on SYNC with the state the robot
// emulator sets, in the scalings of canopen/robot_bus_layout.hpp.
#pragma once

#include <cstdint>
#include <vector>

#include "canopen/robot_bus_layout.hpp"
#include "emu/canopen_slave.hpp"
#include "model/vehicle_state.hpp"

namespace skid::emu {

class LocalizationEmulator final : public CanopenSlave {
 public:
  explicit LocalizationEmulator(std::uint8_t node);
  /// The state reported in the next TPDOs (X, Y, theta, vx, vy, omega); X or Y not finite: "no fix"
  /// (canopen::kPoseNoFix in both).
  void set_state(const model::StateVector<double>& x);

 protected:
  void build_dictionary(std::vector<canopen::OdEntry>& e) override;

 private:
  Object pose_[2] = {{canopen::od::kLocalizationPose, 1}, {canopen::od::kLocalizationPose, 2}};
  Object twist_[4] = {{canopen::od::kLocalizationTwist, 1},
                      {canopen::od::kLocalizationTwist, 2},
                      {canopen::od::kLocalizationTwist, 3},
                      {canopen::od::kLocalizationTwist, 4}};
};

}  // namespace skid::emu
