#include "canopen/robot_bus_layout.hpp"

#include <initializer_list>
#include <limits>

#include "canopen/301/cob_id.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/bus_load.hpp"

namespace skid::canopen {

config::ConfigError RobotBusLayout::check() const {
  for (int i = 0; i < kWheelCount; ++i) {
    if (!is_valid_node_id(drive_node[i])) return {"drive_node", "1..127"};
    for (int j = 0; j < i; ++j)
      if (drive_node[j] == drive_node[i]) return {"drive_node", "pairwise different"};
    if (drive_node[i] == localization_node) return {"localization_node", "different from the drive nodes"};
  }
  if (!is_valid_node_id(localization_node)) return {"localization_node", "1..127"};
  if (sync_cob_id == 0 || sync_cob_id > 0x7FF) return {"sync_cob_id", "0x001..0x7FF"};
  if (!is_valid_sync_counter_overflow(sync_counter_overflow))
    return {"sync_counter_overflow", kSyncCounterOverflowAllowed};
  if (position_schedule == PositionSchedule::kStaggered && sync_counter_overflow % 4 != 0)
    return {"sync_counter_overflow", "a multiple of 4 (staggered position frames)"};
  if (target_cob_id == 0 || target_cob_id > 0x7FF) return {"target_cob_id", "0x001..0x7FF"};
  for (int i = 0; i < kWheelCount; ++i) {
    if (target_cob_id == controlword_cob_id(i)) return {"target_cob_id", "different from 0x200 + drive node"};
    if (target_cob_id == own_target_cob_id(i)) return {"target_cob_id", "different from 0x300 + drive node"};
  }
  if (actuation_delay_periods > 1) return {"actuation_delay_periods", "0 or 1"};
  if (heartbeat_producer_ms == 0) return {"heartbeat_producer_ms", "1..65535"};
  if (heartbeat_timeout_ms <= heartbeat_producer_ms) return {"heartbeat_timeout_ms", "> heartbeat_producer_ms"};
  if (!is_valid_node_id(master_node)) return {"master_node", "1..127"};
  if (master_node == localization_node || wheel_of_node(master_node) >= 0)
    return {"master_node", "different from the drive and localization nodes"};
  if (master_heartbeat_ms == 0) return {"master_heartbeat_ms", "1..65535"};
  if (master_heartbeat_timeout_ms <= master_heartbeat_ms)
    return {"master_heartbeat_timeout_ms", "> master_heartbeat_ms"};
  return {};
}

int RobotBusLayout::wheel_of_node(std::uint8_t node) const {
  for (int i = 0; i < kWheelCount; ++i)
    if (drive_node[i] == node) return i;
  return -1;
}

namespace {
constexpr PdoMapping make(std::initializer_list<PdoMapEntry> entries) {
  PdoMapping m;
  for (const PdoMapEntry& e : entries) m.add(e);
  return m;
}

// the fixed mappings of docs/can-protocol.md, and their frame layouts (computed at compile time: the codec of
// every cycle's frames does not validate them again)
constexpr PdoMapping kControlwordRpdo = make({{od::kControlword, 0, 16}});
constexpr PdoMapping kTargetRpdoMaster = make({{od::kTargetTorque, 0, 16},
                                               {od::kTargetTorque, 0, 16},
                                               {od::kTargetTorque, 0, 16},
                                               {od::kTargetTorque, 0, 16}});
constexpr PdoMapping kOwnTargetRpdo = make({{od::kTargetTorque, 0, 16}});
constexpr PdoMapping kDriveTpdo1 = make({{od::kStatusword, 0, 16}, {od::kTorqueActual, 0, 16}, {od::kVelocityActual, 0, 32}});
constexpr PdoMapping kDriveTpdo2 = make({{od::kPositionActual, 0, 32}});
constexpr PdoMapping kLocalizationTpdo1 = make({{od::kLocalizationPose, 1, 32}, {od::kLocalizationPose, 2, 32}});
constexpr PdoMapping kLocalizationTpdo2 = make({{od::kLocalizationTwist, 1, 16},
                                                {od::kLocalizationTwist, 2, 16},
                                                {od::kLocalizationTwist, 3, 16},
                                                {od::kLocalizationTwist, 4, 16}});
static_assert(kTargetRpdoMaster.count == kWheelCount);

constexpr PdoLayout kControlwordRpdoLayout = pdo_layout(kControlwordRpdo);
constexpr PdoLayout kTargetRpdoMasterLayout = pdo_layout(kTargetRpdoMaster);
constexpr PdoLayout kOwnTargetRpdoLayout = pdo_layout(kOwnTargetRpdo);
constexpr PdoLayout kDriveTpdo1Layout = pdo_layout(kDriveTpdo1);
constexpr PdoLayout kDriveTpdo2Layout = pdo_layout(kDriveTpdo2);
constexpr PdoLayout kLocalizationTpdo1Layout = pdo_layout(kLocalizationTpdo1);
constexpr PdoLayout kLocalizationTpdo2Layout = pdo_layout(kLocalizationTpdo2);
static_assert(kControlwordRpdoLayout.valid && kTargetRpdoMasterLayout.valid && kOwnTargetRpdoLayout.valid &&
              kDriveTpdo1Layout.valid && kDriveTpdo2Layout.valid && kLocalizationTpdo1Layout.valid &&
              kLocalizationTpdo2Layout.valid);
}  // namespace

PdoMapping controlword_rpdo_mapping() { return kControlwordRpdo; }

PdoMapping target_rpdo_mapping(int wheel) {
  PdoMapping m;
  for (int i = 0; i < kWheelCount; ++i)
    m.add(i == wheel ? PdoMapEntry{od::kTargetTorque, 0, 16} : PdoMapEntry{dummy::kInteger16, 0, 16});
  return m;
}

PdoMapping target_rpdo_master_mapping() { return kTargetRpdoMaster; }

PdoMapping own_target_rpdo_mapping() { return kOwnTargetRpdo; }

PdoMapping drive_tpdo1_mapping() { return kDriveTpdo1; }
PdoMapping drive_tpdo2_mapping() { return kDriveTpdo2; }
PdoMapping localization_tpdo1_mapping() { return kLocalizationTpdo1; }
PdoMapping localization_tpdo2_mapping() { return kLocalizationTpdo2; }

// ---- scalings ---------------------------------------------------------------------------------

namespace {
bool finite(double x) { return x == x && x - x == 0.0; }  // false for NaN and +-inf
void flag(bool* saturated) {
  if (saturated != nullptr) *saturated = true;
}
}  // namespace

std::int64_t quantize(double value, double unit, std::int64_t lo, std::int64_t hi, bool* saturated) {
  if (!finite(value) || !(unit > 0.0)) {
    flag(saturated);
    return 0;
  }
  const double r = value / unit;
  if (r >= static_cast<double>(hi) + 0.5) {
    flag(saturated);
    return hi;
  }
  if (r <= static_cast<double>(lo) - 0.5) {
    flag(saturated);
    return lo;
  }
  const std::int64_t q = r >= 0.0 ? static_cast<std::int64_t>(r + 0.5) : -static_cast<std::int64_t>(-r + 0.5);
  return q < lo ? lo : (q > hi ? hi : q);
}

std::int16_t quantize_i16(double value, double unit, bool* saturated) {
  return static_cast<std::int16_t>(quantize(value, unit, -32768, 32767, saturated));
}

std::int32_t quantize_i32(double value, double unit, bool* saturated) {
  return static_cast<std::int32_t>(quantize(value, unit, -2147483648LL, 2147483647LL, saturated));
}

std::int32_t quantize_pose(double value_m, bool* saturated) {
  if (!finite(value_m)) return kPoseNoFix;
  return static_cast<std::int32_t>(quantize(value_m, scale::kPositionM, -2147483647LL, 2147483647LL, saturated));
}

std::int16_t torque_to_permille(double torque_nm, double rated_nm, bool* saturated) {
  if (!(rated_nm > 0.0)) {
    flag(saturated);
    return 0;
  }
  return quantize_i16(torque_nm / rated_nm, scale::kTorquePerPermille, saturated);
}

double permille_to_torque(std::int16_t permille, double rated_nm) {
  return static_cast<double>(permille) * scale::kTorquePerPermille * rated_nm;
}

std::int16_t theta_to_bam(double theta_rad, bool* saturated) {
  const double limit = 4.0e18;  // keep the rounded value inside int64
  const double r = theta_rad / scale::kThetaRad;
  if (!finite(theta_rad) || r > limit || r < -limit) {
    flag(saturated);
    return 0;
  }
  const std::int64_t q = r >= 0.0 ? static_cast<std::int64_t>(r + 0.5) : -static_cast<std::int64_t>(-r + 0.5);
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(static_cast<std::uint64_t>(q) & 0xFFFFu));
}

double ThetaUnwrapper::update(std::int16_t bam) {
  if (!started_) {
    started_ = true;
    turns_raw_ = bam;
  } else {
    // Difference modulo 2^16, taken as the shortest way round.
    const std::int16_t d = static_cast<std::int16_t>(static_cast<std::uint16_t>(
        static_cast<std::uint16_t>(bam) - static_cast<std::uint16_t>(last_)));
    turns_raw_ += d;
  }
  last_ = bam;
  return theta_rad();
}

// ---- frames -----------------------------------------------------------------------------------

namespace {

std::uint64_t u(std::int64_t v) { return static_cast<std::uint64_t>(v); }

hal::CanFrame encode(const PdoLayout& m, std::uint32_t cob, const std::uint64_t* values) {
  hal::CanFrame f;
  encode_pdo(m, values, cob, f);
  return f;
}

bool on_id(const hal::CanFrame& f, std::uint32_t cob) {
  return !f.is_extended() && !f.is_remote() && f.identifier() == cob;
}

}  // namespace

hal::CanFrame encode_torque_targets_raw(const RobotBusLayout& layout, const std::int16_t permille[kWheelCount]) {
  std::uint64_t v[kWheelCount];
  for (int i = 0; i < kWheelCount; ++i) v[i] = u(permille[i]);
  return encode(kTargetRpdoMasterLayout, layout.target_cob_id, v);
}

hal::CanFrame encode_torque_targets(const RobotBusLayout& layout, const double torque_nm[kWheelCount],
                                    const double rated_nm[kWheelCount], bool* saturated) {
  std::int16_t p[kWheelCount];
  for (int i = 0; i < kWheelCount; ++i) p[i] = torque_to_permille(torque_nm[i], rated_nm[i], saturated);
  return encode_torque_targets_raw(layout, p);
}

bool decode_torque_targets_raw(const RobotBusLayout& layout, const hal::CanFrame& frame,
                               std::int16_t permille[kWheelCount]) {
  if (!on_id(frame, layout.target_cob_id)) return false;
  std::uint64_t v[kMaxPdoEntries];
  if (!decode_pdo(kTargetRpdoMasterLayout, frame, v)) return false;
  for (int i = 0; i < kWheelCount; ++i) permille[i] = static_cast<std::int16_t>(sign_extend(v[i], 16));
  return true;
}

hal::CanFrame encode_own_target(const RobotBusLayout& layout, int wheel, std::int16_t permille) {
  const std::uint64_t v[1] = {u(permille)};
  return encode(kOwnTargetRpdoLayout, layout.own_target_cob_id(wheel), v);
}

bool decode_own_target(const RobotBusLayout& layout, const hal::CanFrame& frame, int& wheel, std::int16_t& permille) {
  if (frame.is_extended() || frame.is_remote()) return false;
  const std::uint32_t id = frame.identifier();
  if (function_of(id) != function_code::kRpdo2) return false;
  const int w = layout.wheel_of_node(node_of(id));
  std::uint64_t v[kMaxPdoEntries];
  if (w < 0 || !decode_pdo(kOwnTargetRpdoLayout, frame, v)) return false;
  wheel = w;
  permille = static_cast<std::int16_t>(sign_extend(v[0], 16));
  return true;
}

hal::CanFrame encode_controlword_rpdo(const RobotBusLayout& layout, int wheel, std::uint16_t cw) {
  const std::uint64_t v[1] = {cw};
  return encode(kControlwordRpdoLayout, layout.controlword_cob_id(wheel), v);
}

bool decode_controlword_rpdo(const RobotBusLayout& layout, const hal::CanFrame& frame, int& wheel, std::uint16_t& cw) {
  if (frame.is_extended() || frame.is_remote()) return false;
  const std::uint32_t id = frame.identifier();
  if (function_of(id) != function_code::kRpdo1) return false;
  const int w = layout.wheel_of_node(node_of(id));
  std::uint64_t v[kMaxPdoEntries];
  if (w < 0 || !decode_pdo(kControlwordRpdoLayout, frame, v)) return false;
  wheel = w;
  cw = static_cast<std::uint16_t>(v[0]);
  return true;
}

hal::CanFrame encode_drive_feedback(const RobotBusLayout& layout, int wheel, const DriveFeedback& fb, double rated_nm,
                                    bool* saturated) {
  const std::uint64_t v[3] = {fb.statusword, u(torque_to_permille(fb.torque_nm, rated_nm, saturated)),
                              u(quantize_i32(fb.velocity_radps, scale::kWheelVelocityRadps, saturated))};
  return encode(kDriveTpdo1Layout, layout.drive_tpdo1_cob_id(wheel), v);
}

bool decode_drive_feedback(const RobotBusLayout& layout, const hal::CanFrame& frame,
                           const double rated_nm[kWheelCount], int& wheel, DriveFeedback& fb) {
  if (frame.is_extended() || frame.is_remote()) return false;
  const std::uint32_t id = frame.identifier();
  if (function_of(id) != function_code::kTpdo1) return false;
  const int w = layout.wheel_of_node(node_of(id));
  std::uint64_t v[kMaxPdoEntries];
  if (w < 0 || !decode_pdo(kDriveTpdo1Layout, frame, v)) return false;
  wheel = w;
  fb.statusword = static_cast<std::uint16_t>(v[0]);
  fb.torque_nm = permille_to_torque(static_cast<std::int16_t>(sign_extend(v[1], 16)), rated_nm[w]);
  fb.velocity_radps = static_cast<double>(sign_extend(v[2], 32)) * scale::kWheelVelocityRadps;
  return true;
}

hal::CanFrame encode_drive_position(const RobotBusLayout& layout, int wheel, double position_rad, bool* saturated) {
  const std::uint64_t v[1] = {u(quantize_i32(position_rad, scale::kWheelPositionRad, saturated))};
  return encode(kDriveTpdo2Layout, layout.drive_tpdo2_cob_id(wheel), v);
}

bool decode_drive_position(const RobotBusLayout& layout, const hal::CanFrame& frame, int& wheel, double& position_rad) {
  if (frame.is_extended() || frame.is_remote()) return false;
  const std::uint32_t id = frame.identifier();
  if (function_of(id) != function_code::kTpdo2) return false;
  const int w = layout.wheel_of_node(node_of(id));
  std::uint64_t v[kMaxPdoEntries];
  if (w < 0 || !decode_pdo(kDriveTpdo2Layout, frame, v)) return false;
  wheel = w;
  position_rad = static_cast<double>(sign_extend(v[0], 32)) * scale::kWheelPositionRad;
  return true;
}

hal::CanFrame encode_localization_pose(const RobotBusLayout& layout, const LocalizationState& s, bool* saturated) {
  const bool fix = s.fix && finite(s.x_m) && finite(s.y_m);
  const std::uint64_t v[2] = {u(fix ? quantize_pose(s.x_m, saturated) : kPoseNoFix),
                              u(fix ? quantize_pose(s.y_m, saturated) : kPoseNoFix)};
  return encode(kLocalizationTpdo1Layout, layout.localization_tpdo1_cob_id(), v);
}

hal::CanFrame encode_localization_twist(const RobotBusLayout& layout, const LocalizationState& s, bool* saturated) {
  const std::uint64_t v[4] = {u(theta_to_bam(s.theta_rad, saturated)),
                              u(quantize_i16(s.vx_mps, scale::kVelocityMps, saturated)),
                              u(quantize_i16(s.vy_mps, scale::kVelocityMps, saturated)),
                              u(quantize_i16(s.omega_radps, scale::kOmegaRadps, saturated))};
  return encode(kLocalizationTpdo2Layout, layout.localization_tpdo2_cob_id(), v);
}

bool decode_localization_pose(const RobotBusLayout& layout, const hal::CanFrame& frame, LocalizationState& s) {
  std::uint64_t v[kMaxPdoEntries];
  if (!on_id(frame, layout.localization_tpdo1_cob_id()) || !decode_pdo(kLocalizationTpdo1Layout, frame, v))
    return false;
  const std::int64_t x = sign_extend(v[0], 32), y = sign_extend(v[1], 32);
  s.fix = x != kPoseNoFix && y != kPoseNoFix;
  s.x_m = s.fix ? static_cast<double>(x) * scale::kPositionM : std::numeric_limits<double>::quiet_NaN();
  s.y_m = s.fix ? static_cast<double>(y) * scale::kPositionM : std::numeric_limits<double>::quiet_NaN();
  return true;
}

bool decode_localization_twist(const RobotBusLayout& layout, const hal::CanFrame& frame, LocalizationState& s,
                               std::int16_t* theta_bam) {
  std::uint64_t v[kMaxPdoEntries];
  if (!on_id(frame, layout.localization_tpdo2_cob_id()) || !decode_pdo(kLocalizationTpdo2Layout, frame, v))
    return false;
  const std::int16_t bam = static_cast<std::int16_t>(sign_extend(v[0], 16));
  if (theta_bam != nullptr) *theta_bam = bam;
  s.theta_rad = bam_to_theta(bam);
  s.vx_mps = static_cast<double>(sign_extend(v[1], 16)) * scale::kVelocityMps;
  s.vy_mps = static_cast<double>(sign_extend(v[2], 16)) * scale::kVelocityMps;
  s.omega_radps = static_cast<double>(sign_extend(v[3], 16)) * scale::kOmegaRadps;
  return true;
}

// ---- bus load ---------------------------------------------------------------------------------

namespace {
constexpr int kNodeCount = kWheelCount + 1;
}

BusLoadReport bus_load(const RobotBusLayout& layout, double rate_hz, double bitrate_bps, std::uint8_t own_target_mask) {
  BusLoadReport r;
  const double positions = static_cast<double>(kWheelCount) / static_cast<double>(layout.position_transmission_type());
  const double sync_bytes = layout.sync_counter_overflow != 0 ? 1.0 : 0.0;
  int own = 0;
  for (int w = 0; w < kWheelCount; ++w) own += (own_target_mask >> w) & 1;
  const double shared = own < kWheelCount ? 1.0 : 0.0;  // the shared frame goes out while a drive takes it
  r.frames_per_cycle = 1.0 + shared + own + kWheelCount + positions + 2.0;
  r.bits_per_cycle = static_cast<double>(worst_case_frame_bits(static_cast<std::uint32_t>(sync_bytes))) +
                     shared * static_cast<double>(worst_case_frame_bits(8)) +
                     own * static_cast<double>(worst_case_frame_bits(own_target_rpdo_mapping().dlc())) +
                     kWheelCount * static_cast<double>(worst_case_frame_bits(drive_tpdo1_mapping().dlc())) +
                     positions * static_cast<double>(worst_case_frame_bits(drive_tpdo2_mapping().dlc())) +
                     static_cast<double>(worst_case_frame_bits(localization_tpdo1_mapping().dlc())) +
                     static_cast<double>(worst_case_frame_bits(localization_tpdo2_mapping().dlc()));
  r.heartbeat_bits_per_s =
      kNodeCount * static_cast<double>(worst_case_frame_bits(1)) * 1000.0 / static_cast<double>(layout.heartbeat_producer_ms) +
      static_cast<double>(worst_case_frame_bits(1)) * 1000.0 / static_cast<double>(layout.master_heartbeat_ms);
  r.rate_hz = rate_hz;
  r.bitrate_bps = bitrate_bps;
  r.cyclic_load = bus_load_fraction(r.bits_per_cycle, rate_hz, 0.0, bitrate_bps);
  r.total_load = bus_load_fraction(r.bits_per_cycle, rate_hz, r.heartbeat_bits_per_s, bitrate_bps);
  return r;
}

double max_rate_hz(const RobotBusLayout& layout, double bitrate_bps, double max_fraction, std::uint8_t own_target_mask) {
  const BusLoadReport r = bus_load(layout, 1.0, bitrate_bps, own_target_mask);
  return max_cycle_rate_hz(r.bits_per_cycle, r.heartbeat_bits_per_s, bitrate_bps, max_fraction);
}

}  // namespace skid::canopen
