// The robot's CAN bus (classic CAN, 1 Mbit/s), shared by the firmware (CANopen master) and the host
// emulator of the drives and the localization node: node IDs, COB-IDs, PDO mappings and
// transmission types, the scalings of every value on the wire, and the bus-load budget.
// docs/can-protocol.md is the prose version of this header; docs/skid.dbc decodes captures.
//
// Wheels are numbered as in the paper's eq. (3): 1 front-left, 2 front-right, 3 rear-right,
// 4 rear-left; `wheel` below is the array index 0..3.
//
// Scalings (all values little-endian, two's complement, round to nearest with ties away from zero,
// saturating at the integer range; a saturated or non-finite input sets *saturated, NaN encodes 0):
//   torque (0x6071 target, 0x6077 actual) INTEGER16, 0.1 % (per mille) of the rated torque 0x6076
//     (UNSIGNED32, mN m)
//   wheel velocity 0x606C  INTEGER32, 1e-3 rad/s at the wheel (after the gear)
//   wheel position 0x6064  INTEGER32, 1e-4 rad at the wheel
//   X, Y (0x2000 sub 1, 2) INTEGER32, 1e-4 m (0.1 mm)
//   theta (0x2001 sub 1)   INTEGER16 binary angle, 2 pi / 65536 rad, wrapped to [-pi, pi) (never saturates)
//   vx, vy (0x2001 sub 2, 3) INTEGER16, 1e-3 m/s;  omega (0x2001 sub 4) INTEGER16, 1e-3 rad/s
#pragma once

#include <cstdint>

#include "canopen/301/cob_id.hpp"
#include "canopen/301/pdo.hpp"
#include "config/config_error.hpp"
#include "hal/can_frame.hpp"

namespace skid::canopen {

inline constexpr int kWheelCount = 4;

namespace od {
inline constexpr std::uint16_t kCommunicationCyclePeriod = 0x1006;  ///< UNSIGNED32 us (the SYNC period)
inline constexpr std::uint16_t kSynchronousWindowLength = 0x1007;   ///< UNSIGNED32 us
inline constexpr std::uint16_t kConsumerHeartbeatTime = 0x1016;     ///< sub 1..: UNSIGNED32 node << 16 | ms
inline constexpr std::uint16_t kHeartbeatProducer = 0x1017;  ///< UNSIGNED16 ms
inline constexpr std::uint16_t kSyncCounterOverflow = 0x1019;       ///< UNSIGNED8: 0 or 2..240
inline constexpr std::uint8_t kPdoEventTimerSub = 5;                ///< 0x1400+n / 0x1800+n sub 5, UNSIGNED16 ms
inline constexpr std::uint16_t kAbortConnectionOption = 0x6007;     ///< INTEGER16 (CiA 402)
inline constexpr std::uint16_t kRpdoComm = 0x1400;           ///< + n - 1
inline constexpr std::uint16_t kRpdoMap = 0x1600;
inline constexpr std::uint16_t kTpdoComm = 0x1800;
inline constexpr std::uint16_t kTpdoMap = 0x1A00;
inline constexpr std::uint16_t kControlword = 0x6040;      ///< UNSIGNED16
inline constexpr std::uint16_t kStatusword = 0x6041;       ///< UNSIGNED16
inline constexpr std::uint16_t kQuickStopOption = 0x605A;  ///< INTEGER16 (CiA 402)
inline constexpr std::uint16_t kModesOfOperation = 0x6060; ///< INTEGER8
inline constexpr std::uint16_t kModesOfOperationDisplay = 0x6061;
inline constexpr std::uint16_t kPositionActual = 0x6064;   ///< INTEGER32
inline constexpr std::uint16_t kVelocityActual = 0x606C;   ///< INTEGER32
inline constexpr std::uint16_t kTargetTorque = 0x6071;     ///< INTEGER16, per mille of rated torque
inline constexpr std::uint16_t kMaxTorque = 0x6072;        ///< UNSIGNED16, per mille of rated torque
inline constexpr std::uint16_t kRatedTorque = 0x6076;      ///< UNSIGNED32, mN m
inline constexpr std::uint16_t kTorqueActual = 0x6077;     ///< INTEGER16, per mille of rated torque
inline constexpr std::uint16_t kLocalizationPose = 0x2000; ///< sub 1 X, sub 2 Y: INTEGER32, 0.1 mm
inline constexpr std::uint16_t kLocalizationTwist = 0x2001;///< sub 1 theta, 2 vx, 3 vy, 4 omega: INTEGER16
inline constexpr std::int8_t kModeCyclicSynchronousTorque = 10;
}  // namespace od

/// 0x6007, the drive's reaction when it loses the master (heartbeat consumer, RPDO deadline, bus-off):
/// CiA 402 option codes (negative values are manufacturer-specific).
namespace abort_connection {
inline constexpr std::int16_t kNoAction = 0;
inline constexpr std::int16_t kFaultSignal = 1;     ///< transition 13 to fault
inline constexpr std::int16_t kDisableVoltage = 2;  ///< the disable voltage command
inline constexpr std::int16_t kQuickStop = 3;       ///< the quick stop command
}  // namespace abort_connection

/// The value of a consumer heartbeat time entry (0x1016 sub n): the producer's node ID in bits 16..23, the
/// time in ms in bits 0..15 (CiA 301). Node 0 or time 0: the entry is not used.
constexpr std::uint32_t consumer_heartbeat_entry(std::uint8_t node, std::uint16_t time_ms) {
  return (static_cast<std::uint32_t>(node) << 16) | time_ms;
}

/// How often each drive sends its position frame (TPDO2).
enum class PositionSchedule : std::uint8_t {
  kStaggered = 0,   ///< transmission type 4, SYNC start value = wheel number 1..4: one frame per cycle
  kEveryCycle = 1,  ///< transmission type 1: four frames per cycle
};

struct RobotBusLayout {
  std::uint8_t drive_node[kWheelCount] = {1, 2, 3, 4};
  std::uint8_t localization_node = 16;
  std::uint32_t sync_cob_id = function_code::kSync;
  std::uint8_t sync_counter_overflow = 240;              ///< 0x1019
  std::uint32_t target_cob_id = function_code::kRpdo1;  ///< the shared torque-target RPDO (0x200)
  std::uint8_t actuation_delay_periods = 0;  ///< 0: targets event-driven (255); 1: synchronous (1)
  PositionSchedule position_schedule = PositionSchedule::kStaggered;
  std::uint16_t heartbeat_producer_ms = 100;  ///< 0x1017 of every node
  std::uint16_t heartbeat_timeout_ms = 250;   ///< the master's consumer timeout per node
  std::uint8_t master_node = 127;             ///< the master's node ID: its heartbeat is 0x700 + master_node
  std::uint16_t master_heartbeat_ms = 50;     ///< the master's producer heartbeat time (0x1017 of the master)
  /// The drives' consumer heartbeat time of the master (0x1016 sub 1 of each drive): a drive that hears no
  /// heartbeat of the master for longer applies its abort connection option 0x6007.
  std::uint16_t master_heartbeat_timeout_ms = 150;

  config::ConfigError check() const;

  std::uint8_t target_transmission_type() const { return actuation_delay_periods == 0 ? 255 : 1; }
  std::uint8_t position_transmission_type() const {
    return position_schedule == PositionSchedule::kStaggered ? 4 : 1;
  }
  std::uint8_t position_sync_start(int wheel) const {
    return position_schedule == PositionSchedule::kStaggered ? static_cast<std::uint8_t>(wheel + 1) : 0;
  }
  // The pre-defined connection set (CiA 301): RPDO1 of each drive, TPDO1 and TPDO2 of every node.
  std::uint32_t controlword_cob_id(int wheel) const { return default_rpdo_cob_id(1, drive_node[wheel]); }
  std::uint32_t drive_tpdo1_cob_id(int wheel) const { return default_tpdo_cob_id(1, drive_node[wheel]); }
  std::uint32_t drive_tpdo2_cob_id(int wheel) const { return default_tpdo_cob_id(2, drive_node[wheel]); }
  std::uint32_t localization_tpdo1_cob_id() const { return default_tpdo_cob_id(1, localization_node); }
  std::uint32_t localization_tpdo2_cob_id() const { return default_tpdo_cob_id(2, localization_node); }
  /// The fallback target RPDO of a drive that cannot take the shared frame (no dummy mapping): its RPDO2 in the
  /// pre-defined connection set, 0x300 + node, carrying its own 0x6071 alone.
  std::uint32_t own_target_cob_id(int wheel) const { return default_rpdo_cob_id(2, drive_node[wheel]); }
  /// Wheel index 0..3 of a drive node ID, -1 if none.
  int wheel_of_node(std::uint8_t node) const;
};

// PDO numbers used on each drive (n in 0x1400 + n - 1 etc.).
inline constexpr int kDriveControlwordRpdo = 1;  ///< RPDO1: controlword, COB-ID 0x200 + node
inline constexpr int kDriveTargetRpdo = 2;       ///< RPDO2: the shared targets, COB-ID 0x200
inline constexpr int kDriveFeedbackTpdo = 1;     ///< TPDO1: statusword, torque, velocity
inline constexpr int kDrivePositionTpdo = 2;     ///< TPDO2: position
inline constexpr int kLocalizationPoseTpdo = 1;
inline constexpr int kLocalizationTwistTpdo = 2;

PdoMapping controlword_rpdo_mapping();
/// Four INTEGER16 slots, wheel 1..4 in order; 0x6071 in the drive's own slot, dummy 0x0003 elsewhere.
PdoMapping target_rpdo_mapping(int wheel);
/// The master's view of the same frame: 0x6071 in every slot.
PdoMapping target_rpdo_master_mapping();
/// The fallback target RPDO of one drive: 0x6071 (INTEGER16) alone.
PdoMapping own_target_rpdo_mapping();
PdoMapping drive_tpdo1_mapping();  ///< 0x6041 (16), 0x6077 (16), 0x606C (32)
PdoMapping drive_tpdo2_mapping();  ///< 0x6064 (32)
PdoMapping localization_tpdo1_mapping();  ///< 0x2000:1 (32), 0x2000:2 (32)
PdoMapping localization_tpdo2_mapping();  ///< 0x2001:1..4 (16 each)

// ---- scalings (double <-> integer on the wire) -------------------------------------------------
namespace scale {
inline constexpr double kTorquePerPermille = 1e-3;  ///< of the rated torque
inline constexpr double kWheelVelocityRadps = 1e-3;
inline constexpr double kWheelPositionRad = 1e-4;
inline constexpr double kPositionM = 1e-4;
inline constexpr double kThetaRad = 6.28318530717958647692 / 65536.0;
inline constexpr double kVelocityMps = 1e-3;
inline constexpr double kOmegaRadps = 1e-3;
}  // namespace scale

/// value / unit rounded to nearest (ties away from zero) and saturated to [lo, hi].
std::int64_t quantize(double value, double unit, std::int64_t lo, std::int64_t hi, bool* saturated);
std::int16_t quantize_i16(double value, double unit, bool* saturated);
std::int32_t quantize_i32(double value, double unit, bool* saturated);

/// The localization's "no fix": X and Y (0x2000:1, 2, INTEGER32) both 0x80000000. The wire has no NaN; a
/// localization without a valid estimate (a NaN, a lost fix) reports this value, which no pose takes: a finite
/// X or Y saturates at +-(2^31 - 1) units (+-214748 m).
inline constexpr std::int32_t kPoseNoFix = -2147483647 - 1;
/// A coordinate of the pose on the wire: kPoseNoFix when not finite, else quantize_i32 within +-(2^31 - 1).
std::int32_t quantize_pose(double value_m, bool* saturated);

std::int16_t torque_to_permille(double torque_nm, double rated_torque_nm, bool* saturated);
double permille_to_torque(std::int16_t permille, double rated_torque_nm);
/// 0x6076 (mN m) to N m.
constexpr double rated_torque_nm(std::uint32_t rated_mnm) { return static_cast<double>(rated_mnm) * 1e-3; }

/// Binary angle of theta (wrapped, exact modulo 2 pi); NaN gives 0 and sets *saturated.
std::int16_t theta_to_bam(double theta_rad, bool* saturated);
constexpr double bam_to_theta(std::int16_t bam) { return static_cast<double>(bam) * scale::kThetaRad; }

/// Firmware side: continuous heading from the wrapped binary angle (assumes |d theta| < pi between
/// two samples, i.e. |omega| < 250 rad/s at 500 Hz). The first sample sets the branch.
class ThetaUnwrapper {
 public:
  void reset() { started_ = false; }
  double update(std::int16_t bam);
  double theta_rad() const { return static_cast<double>(turns_raw_) * scale::kThetaRad; }

 private:
  bool started_ = false;
  std::int16_t last_ = 0;
  std::int64_t turns_raw_ = 0;  ///< continuous angle in binary-angle units
};

// ---- frames -------------------------------------------------------------------------------------
/// Master: the shared target frame (COB-ID target_cob_id, DLC 8).
hal::CanFrame encode_torque_targets(const RobotBusLayout& layout, const double torque_nm[kWheelCount],
                                    const double rated_torque_nm[kWheelCount], bool* saturated);
/// Raw variant: per-mille values as on the wire.
hal::CanFrame encode_torque_targets_raw(const RobotBusLayout& layout, const std::int16_t permille[kWheelCount]);
bool decode_torque_targets_raw(const RobotBusLayout& layout, const hal::CanFrame& frame,
                               std::int16_t permille[kWheelCount]);

/// Master: the fallback target frame of drive `wheel` (COB-ID 0x300 + node, DLC 2: its 0x6071 in per mille).
hal::CanFrame encode_own_target(const RobotBusLayout& layout, int wheel, std::int16_t permille);
bool decode_own_target(const RobotBusLayout& layout, const hal::CanFrame& frame, int& wheel, std::int16_t& permille);

/// Master: the RPDO1 frame (COB-ID 0x200 + node, DLC 2) that carries controlword cw to drive `wheel`
/// (the value of a CiA 402 command: canopen::controlword_of, 402/cia402.hpp).
hal::CanFrame encode_controlword_rpdo(const RobotBusLayout& layout, int wheel, std::uint16_t cw);
/// The controlword in a drive's RPDO1 frame; wheel is set to the addressed wheel.
bool decode_controlword_rpdo(const RobotBusLayout& layout, const hal::CanFrame& frame, int& wheel, std::uint16_t& cw);

struct DriveFeedback {
  std::uint16_t statusword = 0;
  double torque_nm = 0.0;        ///< 0x6077 (scaled by the rated torque)
  double velocity_radps = 0.0;   ///< 0x606C, at the wheel
};
hal::CanFrame encode_drive_feedback(const RobotBusLayout& layout, int wheel, const DriveFeedback& fb,
                                    double rated_torque_nm, bool* saturated);
/// wheel is set from the COB-ID; rated_torque_nm[wheel] scales the torque.
bool decode_drive_feedback(const RobotBusLayout& layout, const hal::CanFrame& frame,
                           const double rated_torque_nm[kWheelCount], int& wheel, DriveFeedback& fb);
hal::CanFrame encode_drive_position(const RobotBusLayout& layout, int wheel, double position_rad, bool* saturated);
bool decode_drive_position(const RobotBusLayout& layout, const hal::CanFrame& frame, int& wheel, double& position_rad);

struct LocalizationState {
  double x_m = 0.0, y_m = 0.0;  ///< decoded without a fix: NaN
  bool fix = true;              ///< false: the pose frame carried kPoseNoFix (encoded: also when x or y is not finite)
  double theta_rad = 0.0;  ///< decoded: wrapped to [-pi, pi)
  double vx_mps = 0.0, vy_mps = 0.0, omega_radps = 0.0;
};
hal::CanFrame encode_localization_pose(const RobotBusLayout& layout, const LocalizationState& s, bool* saturated);
hal::CanFrame encode_localization_twist(const RobotBusLayout& layout, const LocalizationState& s, bool* saturated);
/// Sets x_m, y_m and fix only (no fix: either coordinate kPoseNoFix; x_m, y_m NaN).
bool decode_localization_pose(const RobotBusLayout& layout, const hal::CanFrame& frame, LocalizationState& s);
/// Sets theta_rad (wrapped), vx, vy, omega; *theta_bam (may be null) gets the raw angle for the unwrapper.
bool decode_localization_twist(const RobotBusLayout& layout, const hal::CanFrame& frame, LocalizationState& s,
                               std::int16_t* theta_bam);

// ---- bus load -----------------------------------------------------------------------------------
struct BusLoadReport {
  double frames_per_cycle = 0.0;      ///< cyclic frames (average for the staggered position)
  double bits_per_cycle = 0.0;        ///< worst-case bits of the cyclic frames
  double heartbeat_bits_per_s = 0.0;  ///< heartbeats of all nodes, averaged
  double rate_hz = 0.0;
  double bitrate_bps = 0.0;
  double cyclic_load = 0.0;           ///< fraction of the bus, cyclic frames only
  double total_load = 0.0;            ///< with the heartbeats
};

/// Per cycle: SYNC (1 byte), the shared targets (8; unless every drive has its own target RPDO), one own
/// target frame (2) per drive in own_target_mask (bit w: wheel w, the fallback layout chosen at start-up),
/// four drive TPDO1 (8), the position frames (4 bytes each; 4 / transmission type per cycle), localization
/// TPDO1 and TPDO2 (8 each); heartbeats (1 byte) of the 5 nodes every heartbeat_producer_ms and of the
/// master every master_heartbeat_ms on top.
BusLoadReport bus_load(const RobotBusLayout& layout, double rate_hz, double bitrate_bps,
                       std::uint8_t own_target_mask = 0);
/// Highest rate with total_load (heartbeats included) <= max_fraction.
double max_rate_hz(const RobotBusLayout& layout, double bitrate_bps, double max_fraction,
                   std::uint8_t own_target_mask = 0);

}  // namespace skid::canopen
