#include "emu/localization_emulator.hpp"

#include <cmath>

#include "canopen/301/cob_id.hpp"
#include "canopen/robot_bus_layout.hpp"

namespace skid::emu {

using canopen::OdAccess;
namespace od = canopen::od;
namespace scale = canopen::scale;

LocalizationEmulator::LocalizationEmulator(std::uint8_t node) : CanopenSlave(node) { reset_dictionary(); }

void LocalizationEmulator::build_dictionary(std::vector<canopen::OdEntry>& e) {
  add_communication_entries(e);
  for (std::uint8_t s = 1; s <= 2; ++s) e.push_back({od::kLocalizationPose, s, 4, OdAccess::kReadOnly, true, 0});
  for (std::uint8_t s = 1; s <= 4; ++s) e.push_back({od::kLocalizationTwist, s, 2, OdAccess::kReadOnly, true, 0});
  add_pdo_entries(e, true, 1, canopen::default_tpdo_cob_id(1, node()));
  add_pdo_entries(e, true, 2, canopen::default_tpdo_cob_id(2, node()));
}

void LocalizationEmulator::set_state(const model::StateVector<double>& x) {
  bool sat = false;
  auto u32 = [](std::int32_t v) { return static_cast<std::uint32_t>(v); };
  auto u16 = [](std::int16_t v) { return static_cast<std::uint32_t>(static_cast<std::uint16_t>(v)); };
  // Without a valid X and Y (not finite) the node reports "no fix" in both (canopen::kPoseNoFix).
  const bool fix = std::isfinite(x[model::kX]) && std::isfinite(x[model::kY]);
  set(pose_[0], u32(fix ? canopen::quantize_pose(x[model::kX], &sat) : canopen::kPoseNoFix));
  set(pose_[1], u32(fix ? canopen::quantize_pose(x[model::kY], &sat) : canopen::kPoseNoFix));
  set(twist_[0], u16(canopen::theta_to_bam(x[model::kTheta], &sat)));
  set(twist_[1], u16(canopen::quantize_i16(x[model::kVx], scale::kVelocityMps, &sat)));
  set(twist_[2], u16(canopen::quantize_i16(x[model::kVy], scale::kVelocityMps, &sat)));
  set(twist_[3], u16(canopen::quantize_i16(x[model::kOmega], scale::kOmegaRadps, &sat)));
}

}  // namespace skid::emu
