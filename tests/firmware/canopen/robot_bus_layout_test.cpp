// The robot's bus layout: scalings (round to nearest, saturation), frames, theta unwrapping, bus load.
#include <cmath>
#include <cstdint>
#include <limits>

#include "canopen/301/sync.hpp"
#include "canopen/bus_load.hpp"
#include "canopen/robot_bus_layout.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid::canopen;
using skid::hal::CanFrame;

TEST_GROUP(Layout){};

TEST(Layout, DefaultsAreValid) {
  RobotBusLayout l;
  CHECK_TRUE(l.check().ok());
  CHECK_EQUAL(255, l.target_transmission_type());
  l.actuation_delay_periods = 1;
  CHECK_EQUAL(1, l.target_transmission_type());
  l.drive_node[3] = 16;
  STRCMP_EQUAL("localization_node", l.check().field);
}

TEST(Layout, SyncCounterOverflowFollowsTheSyncProducersRule) {
  // 0x1019 per CiA 301: 0 (no counter) or 2..240; the staggered position frames need a multiple of 4
  // on top. Every byte value, against the SYNC producer's own check.
  RobotBusLayout l;
  SyncConfig sync;
  for (int v = 0; v <= 255; ++v) {
    l.sync_counter_overflow = static_cast<std::uint8_t>(v);
    sync.counter_overflow = static_cast<std::uint8_t>(v);
    const bool cia301 = v == 0 || (v >= 2 && v <= 240);
    CHECK_EQUAL(cia301, sync.check().ok());
    l.position_schedule = PositionSchedule::kEveryCycle;
    CHECK_EQUAL(cia301, l.check().ok());
    l.position_schedule = PositionSchedule::kStaggered;
    CHECK_EQUAL(cia301 && v % 4 == 0, l.check().ok());
    if (!cia301) STRCMP_EQUAL("0 or 2..240", l.check().allowed);
  }
}

TEST(Layout, RoundToNearestAndSaturation) {
  bool sat = false;
  CHECK_EQUAL(3, quantize_i16(0.0025, 1e-3, &sat));    // 2.5 -> 3 (ties away from zero)
  CHECK_EQUAL(-3, quantize_i16(-0.0025, 1e-3, &sat));
  CHECK_EQUAL(2, quantize_i16(0.00249, 1e-3, &sat));
  CHECK_FALSE(sat);
  CHECK_EQUAL(32767, quantize_i16(40.0, 1e-3, &sat));
  CHECK_TRUE(sat);
  sat = false;
  CHECK_EQUAL(-32768, quantize_i16(-40.0, 1e-3, &sat));
  CHECK_TRUE(sat);
  sat = false;
  CHECK_EQUAL(0, quantize_i16(0.0 / 0.0 + 0.0, 1e-3, &sat));  // NaN
  CHECK_TRUE(sat);
  sat = false;
  CHECK_EQUAL(500, torque_to_permille(2.5, 5.0, &sat));  // 50 % of rated = 500 per mille
  DOUBLES_EQUAL(2.5, permille_to_torque(500, 5.0), 1e-12);
}

TEST(Layout, ThetaBinaryAngleWrapsAndUnwraps) {
  bool sat = false;
  const double pi = 3.14159265358979323846;
  CHECK_EQUAL(16384, theta_to_bam(pi / 2, &sat));
  CHECK_EQUAL(-32768, theta_to_bam(pi, &sat));  // +pi wraps to -pi
  CHECK_EQUAL(-16384, theta_to_bam(3 * pi / 2, &sat));
  CHECK_EQUAL(16384, theta_to_bam(pi / 2 + 20 * pi, &sat));
  CHECK_FALSE(sat);
  ThetaUnwrapper u;
  double theta = 3.0;
  u.update(theta_to_bam(theta, &sat));
  for (int i = 0; i < 200; ++i) {  // two and a half turns at 0.1 rad per sample
    theta += 0.1;
    DOUBLES_EQUAL(theta, u.update(theta_to_bam(theta, &sat)), scale::kThetaRad);
  }
  for (int i = 0; i < 400; ++i) {
    theta -= 0.1;
    DOUBLES_EQUAL(theta, u.update(theta_to_bam(theta, &sat)), scale::kThetaRad);
  }
}

TEST(Layout, DriveFeedbackFrame) {
  RobotBusLayout l;
  DriveFeedback fb;
  fb.statusword = 0x0237;
  fb.torque_nm = -1.25;       // of 5 N m rated: -250 per mille = 0xFF06
  fb.velocity_radps = 2.5;    // 2500 mrad/s = 0x000009C4
  bool sat = false;
  const CanFrame f = encode_drive_feedback(l, 2, fb, 5.0, &sat);
  const std::uint8_t expect[8] = {0x37, 0x02, 0x06, 0xFF, 0xC4, 0x09, 0x00, 0x00};
  CHECK_EQUAL(0x183u, f.id);
  CHECK_EQUAL(8, f.dlc);
  MEMCMP_EQUAL(expect, f.data, 8);
  const double rated[4] = {1, 1, 5.0, 1};
  int wheel = -1;
  DriveFeedback back;
  CHECK_TRUE(decode_drive_feedback(l, f, rated, wheel, back));
  CHECK_EQUAL(2, wheel);
  DOUBLES_EQUAL(-1.25, back.torque_nm, 1e-12);
  DOUBLES_EQUAL(2.5, back.velocity_radps, 1e-12);
  double pos = 0;
  const CanFrame p = encode_drive_position(l, 0, -1.0, &sat);  // -10000 = 0xFFFFD8F0
  const std::uint8_t pe[4] = {0xF0, 0xD8, 0xFF, 0xFF};
  CHECK_EQUAL(0x281u, p.id);
  CHECK_EQUAL(4, p.dlc);
  MEMCMP_EQUAL(pe, p.data, 4);
  CHECK_TRUE(decode_drive_position(l, p, wheel, pos));
  CHECK_EQUAL(0, wheel);
  DOUBLES_EQUAL(-1.0, pos, 1e-12);
}

TEST(Layout, LocalizationFrames) {
  RobotBusLayout l;
  LocalizationState s;
  s.x_m = 1.23456;   // 12346 (0.1 mm) = 0x0000303A
  s.y_m = -0.5;      // -5000 = 0xFFFFEC78
  s.theta_rad = -3.14159265358979323846 / 2;  // -16384 = 0xC000
  s.vx_mps = 0.8;    // 800 = 0x0320
  s.vy_mps = -0.01;  // -10 = 0xFFF6
  s.omega_radps = 0.3;  // 300 = 0x012C
  bool sat = false;
  const CanFrame a = encode_localization_pose(l, s, &sat);
  const CanFrame b = encode_localization_twist(l, s, &sat);
  CHECK_FALSE(sat);
  const std::uint8_t ea[8] = {0x3A, 0x30, 0x00, 0x00, 0x78, 0xEC, 0xFF, 0xFF};
  const std::uint8_t eb[8] = {0x00, 0xC0, 0x20, 0x03, 0xF6, 0xFF, 0x2C, 0x01};
  CHECK_EQUAL(0x190u, a.id);
  CHECK_EQUAL(0x290u, b.id);
  MEMCMP_EQUAL(ea, a.data, 8);
  MEMCMP_EQUAL(eb, b.data, 8);
  LocalizationState r;
  std::int16_t bam = 0;
  CHECK_TRUE(decode_localization_pose(l, a, r));
  CHECK_TRUE(decode_localization_twist(l, b, r, &bam));
  DOUBLES_EQUAL(1.2346, r.x_m, 1e-12);
  DOUBLES_EQUAL(-0.5, r.y_m, 1e-12);
  CHECK_EQUAL(-16384, bam);
  DOUBLES_EQUAL(0.8, r.vx_mps, 1e-12);
  s.vx_mps = 40.0;
  encode_localization_twist(l, s, &sat);
  CHECK_TRUE(sat);
}

TEST(Layout, BusLoadNumbers) {
  CHECK_EQUAL(65u, worst_case_frame_bits(1));
  CHECK_EQUAL(95u, worst_case_frame_bits(4));
  CHECK_EQUAL(135u, worst_case_frame_bits(8));
  RobotBusLayout l;
  BusLoadReport r = bus_load(l, 500.0, 1e6);
  DOUBLES_EQUAL(9.0, r.frames_per_cycle, 1e-12);
  DOUBLES_EQUAL(1105.0, r.bits_per_cycle, 1e-12);
  DOUBLES_EQUAL(0.5525, r.cyclic_load, 1e-12);
  // 5 nodes x 10/s x 65 bits, and the master's heartbeat: 20/s x 65 bits
  DOUBLES_EQUAL(3250.0 + 1300.0, r.heartbeat_bits_per_s, 1e-9);
  DOUBLES_EQUAL(0.5525 + 0.00455, r.total_load, 1e-12);
  CHECK_TRUE(r.total_load < 0.6);
  DOUBLES_EQUAL((0.6e6 - 4550.0) / 1105.0, max_rate_hz(l, 1e6, 0.6), 1e-9);
  // Drive 3 on its own target RPDO (no dummy mapping): the shared frame stays, plus 75 bits; all four on their
  // own: four 2-byte frames instead of the shared one.
  r = bus_load(l, 500.0, 1e6, 1u << 2);
  DOUBLES_EQUAL(10.0, r.frames_per_cycle, 1e-12);
  DOUBLES_EQUAL(1105.0 + 75.0, r.bits_per_cycle, 1e-12);
  r = bus_load(l, 500.0, 1e6, 0x0F);
  DOUBLES_EQUAL(12.0, r.frames_per_cycle, 1e-12);
  DOUBLES_EQUAL(1105.0 - 135.0 + 4 * 75.0, r.bits_per_cycle, 1e-12);
  DOUBLES_EQUAL((0.6e6 - 4550.0) / 1270.0, max_rate_hz(l, 1e6, 0.6, 0x0F), 1e-9);
  l.position_schedule = PositionSchedule::kEveryCycle;
  r = bus_load(l, 500.0, 1e6);
  DOUBLES_EQUAL(12.0, r.frames_per_cycle, 1e-12);
  DOUBLES_EQUAL(1390.0, r.bits_per_cycle, 1e-12);
  DOUBLES_EQUAL(0.695, r.cyclic_load, 1e-12);
}

TEST(Layout, APoseWithoutAFixIsSentAsNoFixAndAFinitePoseNeverIs) {
  RobotBusLayout l;
  LocalizationState s;
  s.x_m = std::numeric_limits<double>::quiet_NaN();
  s.y_m = 2.0;
  const CanFrame a = encode_localization_pose(l, s, nullptr);
  const std::uint8_t no_fix[8] = {0x00, 0x00, 0x00, 0x80, 0x00, 0x00, 0x00, 0x80};  // INT32_MIN twice
  MEMCMP_EQUAL(no_fix, a.data, 8);
  LocalizationState r;
  CHECK_TRUE(decode_localization_pose(l, a, r));
  CHECK_FALSE(r.fix);
  CHECK_TRUE(std::isnan(r.x_m) && std::isnan(r.y_m));
  // The most negative finite pose saturates one unit above the marker: -(2^31 - 1) x 0.1 mm.
  s.x_m = -1e9;
  s.y_m = -214748.3648;  // exactly INT32_MIN units: still a fix
  bool sat = false;
  const CanFrame b = encode_localization_pose(l, s, &sat);
  CHECK_TRUE(sat);
  const std::uint8_t lowest[8] = {0x01, 0x00, 0x00, 0x80, 0x01, 0x00, 0x00, 0x80};
  MEMCMP_EQUAL(lowest, b.data, 8);
  CHECK_TRUE(decode_localization_pose(l, b, r));
  CHECK_TRUE(r.fix);
  DOUBLES_EQUAL(-214748.3647, r.x_m, 1e-6);
  // One coordinate at the marker is enough to mean no fix (a valid encoder never sends it).
  CanFrame c = b;
  c.data[0] = 0x00;
  CHECK_TRUE(decode_localization_pose(l, c, r));
  CHECK_FALSE(r.fix);
}
