// The wheel allocation against hand-computed cases and against a brute-force search over a fine grid of the
// feasible box (random demands and wheel speeds): the lexicographic optimum for the priority modes, the
// weighted optimum; the envelope bounds against the drive's limit as the plant applies it.
#include <cmath>
#include <random>

#include "control/wheel_allocation.hpp"
#include "math/fixed/q31_32.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using control::Allocation;
using control::AllocationConfig;
using control::AllocationPriority;
using control::WheelBounds;

namespace {

const model::VehicleParams<double> kVehicle{};

WheelBounds<double> bounds_at(const double (&speed)[4], double cap = 100.0) {
  model::MotorEnvelope<double> m;
  const double caps[4] = {cap, cap, cap, cap};
  return control::wheel_bounds(m, speed, caps);
}

AllocationConfig<double> alloc_config(AllocationPriority p, double w = 0.1) {
  AllocationConfig<double> c;
  c.priority = p;
  c.thrust_weight_m2 = w;
  return c;
}

/// The drive's limit as the envelope used to be written (clamp to the peak, then the motoring line).
double reference_limit(const model::MotorEnvelope<double>& m, double c, double w) {
  double t = std::fmax(-m.peak_torque_nm, std::fmin(m.peak_torque_nm, c));
  if (t * w > 0) {
    const double line = std::fmax(0.0, m.stall_torque_nm * (1 - std::fabs(w) / m.no_load_speed_radps));
    t = std::fmax(-line, std::fmin(line, t));
  }
  return t;
}

}  // namespace

TEST_GROUP(WheelAllocation){};

TEST(WheelAllocation, BoundsAreWhatThePlantsLimitLetsThrough) {
  const model::MotorEnvelope<double> m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> cmd(-300, 300), speed(-20, 20);
  for (int i = 0; i < 20000; ++i) {
    const double c = cmd(rng), w = i % 7 == 0 ? 0.0 : speed(rng);
    const auto b = m.bounds(w);
    DOUBLES_EQUAL(reference_limit(m, c, w), m.limit(c, w), 0.0);
    CHECK(b.lo_nm <= 0.0 && b.hi_nm >= 0.0);
    // The bounds are attained: a command beyond them is delivered as the bound itself.
    DOUBLES_EQUAL(b.hi_nm, reference_limit(m, 1e6, w), 0.0);
    DOUBLES_EQUAL(b.lo_nm, reference_limit(m, -1e6, w), 0.0);
  }
  // At 10 rad/s the motoring side follows the line, 200 (1 - 10/15) = 66.67 N m; braking keeps the peak.
  DOUBLES_EQUAL(200.0 / 3.0, m.bounds(10.0).hi_nm, 1e-12);
  DOUBLES_EQUAL(-100.0, m.bounds(10.0).lo_nm, 0.0);
  DOUBLES_EQUAL(-200.0 / 3.0, m.bounds(-10.0).lo_nm, 1e-12);
  DOUBLES_EQUAL(0.0, m.bounds(16.0).hi_nm, 0.0);
  // 0x6072: 100 / 30 N m -> 3333 per mille; disabled: the INTEGER16 range.
  CHECK_EQUAL(3333, m.max_torque_permille());
  model::MotorEnvelope<double> off = m;
  off.enabled = false;
  CHECK_EQUAL(32767, off.max_torque_permille());
}

TEST(WheelAllocation, HandCasesAtRest) {
  // At rest every wheel gives +-100 N m: each side +-500 N, F1 in +-2000 N, F2 in +-630 N m.
  const double rest[4] = {0, 0, 0, 0};
  const WheelBounds<double> b = bounds_at(rest);
  // Inside: the exact inverse of (9), no flag: F1 = 400, F2 = 63 -> F_L = 50, F_R = 150 N, 10 and 30 N m.
  Allocation<double> a = control::allocate(kVehicle, b, 400.0, 63.0, alloc_config(AllocationPriority::kYaw));
  DOUBLES_EQUAL(10.0, a.torque.nm[0], 1e-12);
  DOUBLES_EQUAL(30.0, a.torque.nm[1], 1e-12);
  DOUBLES_EQUAL(30.0, a.torque.nm[2], 1e-12);
  DOUBLES_EQUAL(10.0, a.torque.nm[3], 1e-12);
  CHECK_FALSE(a.limits.any());
  // Too much thrust, no yaw: F1 = 2000 N (every wheel at 100 N m), F1_high.
  a = control::allocate(kVehicle, b, 3000.0, 0.0, alloc_config(AllocationPriority::kYaw));
  DOUBLES_EQUAL(2000.0, a.u[0], 1e-9);
  DOUBLES_EQUAL(0.0, a.u[1], 1e-9);
  CHECK(a.limits.F1_high && !a.limits.F1_low && !a.limits.F2());
  // Yaw first: F2 = 1000 N m asks D = 1587 N > 1000 N; D = 1000 (F2 = 630 N m, F2_left) leaves F1 = 0 only.
  a = control::allocate(kVehicle, b, 800.0, 1000.0, alloc_config(AllocationPriority::kYaw));
  DOUBLES_EQUAL(630.0, a.u[1], 1e-9);
  DOUBLES_EQUAL(0.0, a.u[0], 1e-9);
  CHECK(a.limits.F2_left && a.limits.F1_high && !a.limits.F2_right);
  // Thrust first, the same demand: F1 = 800 (S = 400 of +-1000), then D in [-600, 600] -> F2 = 378 N m.
  a = control::allocate(kVehicle, b, 800.0, 1000.0, alloc_config(AllocationPriority::kThrust));
  DOUBLES_EQUAL(800.0, a.u[0], 1e-9);
  DOUBLES_EQUAL(2 * 0.315 * 600.0, a.u[1], 1e-9);
  CHECK(a.limits.F2_left && !a.limits.F1());
  // A clockwise demand beyond the box: F2_right.
  a = control::allocate(kVehicle, b, 0.0, -2000.0, alloc_config(AllocationPriority::kYaw));
  DOUBLES_EQUAL(-630.0, a.u[1], 1e-9);
  CHECK(a.limits.F2_right && !a.limits.F2_left && !a.limits.F1());
}

TEST(WheelAllocation, HandCaseOnTheMotoringLine) {
  // Left wheels at 10 rad/s (motoring limit 66.67 N m), right at rest: F_L in [-500, 333.3] N.
  const double speed[4] = {10, 0, 0, 10};
  const WheelBounds<double> b = bounds_at(speed);
  const Allocation<double> a = control::allocate(kVehicle, b, 4000.0, 0.0, alloc_config(AllocationPriority::kThrust));
  DOUBLES_EQUAL(2 * (1000.0 / 3.0 + 500.0), a.u[0], 1e-9);  // S = 333.3 + 500
  DOUBLES_EQUAL(200.0 / 3.0, a.torque.nm[0], 1e-9);
  DOUBLES_EQUAL(100.0, a.torque.nm[1], 1e-9);
  CHECK(a.limits.F1_high);
  // Thrust first leaves D = 500 - 333.3 = 166.7 N: F2 = 105 N m where 0 was asked, so it is flagged.
  CHECK(a.limits.F2_right);
}

TEST(WheelAllocation, UnequalWheelsOfASideShareTheSideForce) {
  // Front-left at 12 rad/s (40 N m motoring), rear-left at rest (100 N m): the left side can give 700 N.
  const double speed[4] = {12, 0, 0, 0};
  const WheelBounds<double> b = bounds_at(speed);
  const Allocation<double> a = control::allocate(kVehicle, b, 2400.0, 0.0, alloc_config(AllocationPriority::kThrust));
  DOUBLES_EQUAL(40.0, a.torque.nm[0], 1e-9);
  DOUBLES_EQUAL(100.0, a.torque.nm[3], 1e-9);
  DOUBLES_EQUAL(350.0, a.side.left_n, 1e-9);
  DOUBLES_EQUAL(2 * (350.0 + 500.0), a.u[0], 1e-9);
}

namespace {

struct Grid {
  // Feasible side-force box on an n x n grid.
  double l0, l1, r0, r1;
  int n;
  double l(int i) const { return l0 + (l1 - l0) * i / (n - 1); }
  double r(int j) const { return r0 + (r1 - r0) * j / (n - 1); }
  double h() const { return std::fmax(l1 - l0, r1 - r0) / (n - 1); }
};

}  // namespace

TEST(WheelAllocation, PriorityModesAreTheLexicographicOptimumOfABruteForceSearch) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> speed(-17, 17), f1(-4500, 4500), f2(-1500, 1500);
  const double tau = kVehicle.tau_m;
  for (int trial = 0; trial < 300; ++trial) {
    const double w[4] = {speed(rng), speed(rng), speed(rng), speed(rng)};
    const WheelBounds<double> b = bounds_at(w);
    const control::SideForceBox<double> box = control::side_force_box(kVehicle, b);
    const Grid g{box.left_lo, box.left_hi, box.right_lo, box.right_hi, 301};
    const double F1d = trial % 5 == 0 ? 0.3 * f1(rng) : f1(rng), F2d = f2(rng);
    const double Sd = F1d / 2, Dd = F2d / (2 * tau);
    for (AllocationPriority p : {AllocationPriority::kYaw, AllocationPriority::kThrust}) {
      const Allocation<double> a = control::allocate(kVehicle, b, F1d, F2d, alloc_config(p));
      // Feasible: every torque within its wheel's bounds, u from the torques by (9).
      for (int k = 0; k < 4; ++k) CHECK(a.torque.nm[k] >= b.lo_nm[k] - 1e-9 && a.torque.nm[k] <= b.hi_nm[k] + 1e-9);
      const model::SideForces<double> sf = model::wheel_torques_to_side_forces(kVehicle, a.torque);
      DOUBLES_EQUAL(2 * (sf.left_n + sf.right_n), a.u[0], 1e-8);
      DOUBLES_EQUAL(2 * tau * (sf.right_n - sf.left_n), a.u[1], 1e-8);
      const double Sa = a.u[0] / 2, Da = a.u[1] / (2 * tau);
      // First key: |D - Dd| (yaw) or |S - Sd| (thrust); second key within the first's optimum.
      const double first_a = p == AllocationPriority::kYaw ? std::fabs(Da - Dd) : std::fabs(Sa - Sd);
      const double second_a = p == AllocationPriority::kYaw ? std::fabs(Sa - Sd) : std::fabs(Da - Dd);
      const double first_at = p == AllocationPriority::kYaw ? Da : Sa;
      double best_first = 1e300;
      for (int i = 0; i < g.n; ++i)
        for (int j = 0; j < g.n; ++j) {
          const double S = g.l(i) + g.r(j), D = g.r(j) - g.l(i);
          const double first = p == AllocationPriority::kYaw ? std::fabs(D - Dd) : std::fabs(S - Sd);
          const double second = p == AllocationPriority::kYaw ? std::fabs(S - Sd) : std::fabs(D - Dd);
          best_first = std::fmin(best_first, first);
          CHECK(first_a <= first + 1e-9);  // no grid point is better in the first key
          const double at = p == AllocationPriority::kYaw ? D : S;
          if (std::fabs(at - first_at) <= g.h() / 2) CHECK(second_a <= second + 2 * g.h());
        }
      CHECK(first_a >= best_first - 2 * g.h());  // and the grid gets as close (the optimum is attained)
      // Flags: a direction is flagged exactly when the demand lies beyond what was achieved.
      const bool F2_cut = std::fabs(Da - Dd) > 1e-9, F1_cut = std::fabs(Sa - Sd) > 1e-9;
      CHECK_EQUAL(F2_cut && Dd > Da, a.limits.F2_left);
      CHECK_EQUAL(F2_cut && Dd < Da, a.limits.F2_right);
      CHECK_EQUAL(F1_cut && Sd > Sa, a.limits.F1_high);
      CHECK_EQUAL(F1_cut && Sd < Sa, a.limits.F1_low);
    }
  }
}

TEST(WheelAllocation, WeightedModeIsTheOptimumOfABruteForceSearch) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> speed(-17, 17), f1(-4500, 4500), f2(-1500, 1500), weight(0.01, 2.0);
  for (int trial = 0; trial < 300; ++trial) {
    const double w[4] = {speed(rng), speed(rng), speed(rng), speed(rng)};
    const WheelBounds<double> b = bounds_at(w);
    const control::SideForceBox<double> box = control::side_force_box(kVehicle, b);
    const Grid g{box.left_lo, box.left_hi, box.right_lo, box.right_hi, 401};
    const double F1d = trial % 4 == 0 ? 0.2 * f1(rng) : f1(rng), F2d = trial % 4 == 0 ? 0.2 * f2(rng) : f2(rng);
    const double wt = weight(rng);
    const Allocation<double> a = control::allocate(kVehicle, b, F1d, F2d, alloc_config(AllocationPriority::kWeighted, wt));
    auto cost = [&](double F1, double F2) { return wt * (F1 - F1d) * (F1 - F1d) + (F2 - F2d) * (F2 - F2d); };
    for (int k = 0; k < 4; ++k) CHECK(a.torque.nm[k] >= b.lo_nm[k] - 1e-9 && a.torque.nm[k] <= b.hi_nm[k] + 1e-9);
    const double Ja = cost(a.u[0], a.u[1]);
    double best = 1e300;
    for (int i = 0; i < g.n; ++i)
      for (int j = 0; j < g.n; ++j) {
        const Eigen::Vector2d u = control::inputs_of(kVehicle, g.l(i), g.r(j));
        best = std::fmin(best, cost(u[0], u[1]));
      }
    CHECK(Ja <= best * (1 + 1e-12) + 1e-6);  // at least as good as every grid point
    // and not better than the optimum by more than the grid can miss (Lipschitz bound of the cost on a cell)
    const double grad = 2 * std::sqrt(best + 1) * (2 * std::sqrt(wt) + 2 * kVehicle.tau_m) * g.h() + 1e-6;
    CHECK(Ja >= best - grad);
    if (Ja > 1e-6) CHECK(a.limits.any());
  }
}

TEST(WheelAllocation, FixedPointAgreesWithDoubleAndDoesNotOverflowOnHugeDemands) {
  using Q = math::fixed::Q31_32;
  const model::VehicleParams<Q> vq = kVehicle.cast<Q>();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(-17, 17), f1(-4500, 4500), f2(-1500, 1500);
  for (AllocationPriority p : {AllocationPriority::kYaw, AllocationPriority::kThrust, AllocationPriority::kWeighted}) {
    for (int trial = 0; trial < 200; ++trial) {
      const double w[4] = {speed(rng), speed(rng), speed(rng), speed(rng)};
      const Q wq[4] = {Q(w[0]), Q(w[1]), Q(w[2]), Q(w[3])};
      const Q capq[4] = {Q(100), Q(100), Q(100), Q(100)};
      const double F1d = trial % 10 == 0 ? 1.4e8 : f1(rng), F2d = trial % 10 == 0 ? -3e7 : f2(rng);
      math::ArithmeticEvents ev;
      Allocation<Q> aq;
      {
        const math::ArithmeticScope<Q> scope(ev);
        aq = control::allocate(vq, control::wheel_bounds(model::MotorEnvelope<Q>{}, wq, capq), Q(F1d), Q(F2d),
                               alloc_config(p).cast<Q>());
      }
      CHECK_EQUAL(0u, ev.total());
      // The double allocation of the same (quantised) inputs.
      double wd[4];
      for (int k = 0; k < 4; ++k) wd[k] = static_cast<double>(wq[k]);
      const Allocation<double> ad = control::allocate(kVehicle, bounds_at(wd), F1d, F2d, alloc_config(p));
      DOUBLES_EQUAL(ad.u[0], static_cast<double>(aq.u[0]), 1e-4);
      DOUBLES_EQUAL(ad.u[1], static_cast<double>(aq.u[1]), 1e-4);
      CHECK_EQUAL(ad.limits.bits(), aq.limits.bits());
    }
  }
}

TEST(WheelAllocation, YawRateGuardPassesWithinTheLimitAndBrakesTheExcessInOnePeriod) {
  AllocationConfig<double> c;
  c.max_yaw_rate_radps = 3.5;
  const double J = kVehicle.inertia_kgm2, T = 0.002;
  // Within the limit, either direction of the moment, the demand passes untouched.
  for (double omega : {-3.5, -1.0, 0.0, 2.0, 3.5})
    for (double F2d : {-5e4, -100.0, 0.0, 100.0, 5e4}) {
      const control::YawGuard<double> g = control::limit_yaw_rate(kVehicle, F2d, omega, T, c);
      DOUBLES_EQUAL(F2d, g.F2_nm, 0);
      CHECK_FALSE(g.limits.any());
    }
  // Above it: at most -J (omega - limit) / T, the moment that removes the excess over one period (hand value:
  // 20 kg m^2 * 0.1 rad/s / 2 ms = 1000 N m of braking); a demand that brakes harder passes.
  control::YawGuard<double> g = control::limit_yaw_rate(kVehicle, 630.0, 3.6, T, c);
  DOUBLES_EQUAL(-J * 0.1 / T, g.F2_nm, 1e-9);
  DOUBLES_EQUAL(-1000.0, g.F2_nm, 1e-9);
  CHECK_TRUE(g.limits.F2_left);
  CHECK_FALSE(g.limits.F2_right || g.limits.F1());
  g = control::limit_yaw_rate(kVehicle, -2000.0, 3.6, T, c);
  DOUBLES_EQUAL(-2000.0, g.F2_nm, 0);
  CHECK_FALSE(g.limits.any());
  // Mirrored below -limit.
  g = control::limit_yaw_rate(kVehicle, -630.0, -3.6, T, c);
  DOUBLES_EQUAL(1000.0, g.F2_nm, 1e-9);
  CHECK_TRUE(g.limits.F2_right);
  CHECK_FALSE(g.limits.F2_left);
  // On the yaw dynamics J omega_dot = F2 - M_r (4) with M_r >= 0 resisting, one period with the guarded moment
  // ends at or below the limit.
  for (double omega : {3.51, 4.0, 6.0, 10.0}) {
    const double F2 = control::limit_yaw_rate(kVehicle, 1e6, omega, T, c).F2_nm;
    for (double Mr : {0.0, 50.0, 400.0}) CHECK(omega + T * (F2 - Mr) / J <= 3.5 + 1e-12);
  }
}
