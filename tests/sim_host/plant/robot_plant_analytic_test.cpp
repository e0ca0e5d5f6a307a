// dopri5 (RobotPlant::advance_period, the firmware-mode plant) against closed-form solutions of the plant itself.
// Driving straight (vy = omega = 0, the four wheel torques equal tau, motors unlimited, constant terrain), the
// lateral friction and the moments vanish by symmetry and (4)-(5) reduce to
//     dvx/dt = A - C tanh(beta vx),   A = 4 tau / (r m),   C = f_r g,
//     dX/dt = cos(theta0) vx,  dY/dt = sin(theta0) vx.
// With u = beta vx, G(u) = (A u + C ln|A cosh u - C sinh u|) / (A^2 - C^2) has dG/du = 1 / (A - C tanh u), so
// G(u(t)) - G(u0) = beta t (solved for u by bisection here). Coasting (A = 0) it is explicit:
// sinh(u(t)) = sinh(u0) exp(-C beta t), the speed runs into the steep part of the smooth sign near zero slip
// (|vx| < 1/beta = 1 cm/s) where the step control has to cope with a large Jacobian (C beta ~ 98 1/s).
// X is checked against Simpson quadrature of the closed-form vx (4000 intervals).
//
// Bounds: a step is accepted when its local error is below abs_tol + rel_tol |x| (1e-7 m/s + 1e-8 |vx| for vx,
// 1e-9 m + 1e-8 |X| for X, X < 1.2 m here); the 750 periods take one step each (a step never spans a period
// boundary), so the global error is at most the sum of the local bounds, 750 * 1.15e-7 = 8.6e-5 m/s for vx and
// 750 * 1.3e-8 = 1e-5 m for X. The tests assert 1e-6 (measured: 1.3e-9 m/s and 1.6e-9 m accelerating from rest,
// 1.1e-10 m/s coasting; the same with the speeds' former tolerance of 1e-8 m/s).
#include <cmath>

#include "plant/robot_plant.hpp"
#include "scenario/scenario_parser.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;

namespace {

constexpr double kPeriodS = 2e-3;
constexpr int kPeriods = 750;  // 1.5 s
constexpr double kTheta0 = 0.3;

struct Straight {
  sim::Scenario sc;
  double A = 0, C = 0, beta = 0;
};

Straight straight(double tau_nm) {
  Straight s;
  s.sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/paper-poly.yaml");
  s.sc.terrain = sim::TerrainMap{};  // constant mu 0.9, f_r 0.1
  const auto& v = s.sc.plant.vehicle;
  s.A = 4 * tau_nm / (v.wheel_radius_m * v.mass_kg);
  s.C = s.sc.terrain.fr * v.gravity_mps2;
  s.beta = s.sc.plant.beta;
  return s;
}

/// ln|A cosh u - C sinh u| without overflow for u >= 0
double log_term(double A, double C, double u) {
  return u + std::log(std::fabs(0.5 * (A - C) + 0.5 * (A + C) * std::exp(-2 * u)));
}

double G(double A, double C, double u) { return (A * u + C * log_term(A, C, u)) / (A * A - C * C); }

/// vx(t) of dvx/dt = A - C tanh(beta vx) from v0 > 0
double vx_exact(const Straight& s, double v0, double t) {
  const double u0 = s.beta * v0;
  if (s.A == 0) return std::asinh(std::sinh(u0) * std::exp(-s.C * s.beta * t)) / s.beta;
  const double target = G(s.A, s.C, u0) + s.beta * t;  // G increases with u while A > C tanh u
  double lo = u0, hi = u0 + s.beta * (s.A + s.C) * t + 1;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (G(s.A, s.C, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) / s.beta;
}

double distance_exact(const Straight& s, double v0, double t) {
  const int n = 4000;
  const double h = t / n;
  double sum = vx_exact(s, v0, 0) + vx_exact(s, v0, t);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * vx_exact(s, v0, i * h);
  return sum * h / 3;
}

struct Errors {
  double vx = 0, X = 0, Y_off_line = 0, lateral = 0;
  sim::AdaptiveStats stats;
  double vx_end = 0;
};

Errors drive(const Straight& s, double tau_nm, double v0) {
  sim::RobotPlantConfig cfg = sim::robot_plant_config(s.sc);
  cfg.motor.enabled = false;
  cfg.integrator = sim::PlantIntegrator::kDopri5;
  const sim::Plant plant(s.sc.plant.vehicle, s.beta, s.sc.terrain);
  sim::State x0;
  x0 << 0, 0, kTheta0, v0, 0, 0;
  sim::RobotPlant robot(plant, cfg, x0);
  robot.set_torque_targets({{tau_nm, tau_nm, tau_nm, tau_nm}});
  Errors e;
  for (int k = 1; k <= kPeriods; ++k) {
    robot.advance_period(kPeriodS, [](double, double, const sim::State&) { return true; });
    const sim::State& x = robot.state();
    const double t = k * kPeriodS;
    e.vx = std::max(e.vx, std::fabs(x[model::kVx] - vx_exact(s, v0, t)));
    e.Y_off_line = std::max(e.Y_off_line, std::fabs(x[model::kY] * std::cos(kTheta0) - x[model::kX] * std::sin(kTheta0)));
    e.lateral = std::max({e.lateral, std::fabs(x[model::kVy]), std::fabs(x[model::kOmega]),
                          std::fabs(x[model::kTheta] - kTheta0)});
    if (k % 250 == 0) {
      const double d = std::hypot(x[model::kX], x[model::kY]);
      e.X = std::max(e.X, std::fabs(d - distance_exact(s, v0, t)));
    }
  }
  e.stats = robot.integration_stats();
  e.vx_end = robot.state()[model::kVx];
  return e;
}

}  // namespace

TEST_GROUP(RobotPlantAnalytic){};

TEST(RobotPlantAnalytic, accelerating_straight_against_the_implicit_closed_form) {
  const Straight s = straight(0);
  const double tau = 2 * s.C * s.sc.plant.vehicle.wheel_radius_m * s.sc.plant.vehicle.mass_kg / 4;  // A = 2 C
  const Straight a = straight(tau);
  DOUBLES_EQUAL(2 * a.C, a.A, 1e-12);
  const Errors e = drive(a, tau, 0.0);  // from rest: through the steep part of the smooth sign
  CHECK(e.vx_end > 1.4);  // vx(1.5 s) ~ C * 1.5 = 1.47 m/s (tanh(beta vx) = 1 within rounding above 0.4 m/s)
  CHECK(e.vx < 1e-6);
  CHECK(e.X < 1e-6);
  CHECK(e.Y_off_line < 1e-12);
  CHECK(e.lateral < 1e-12);
  CHECK_EQUAL(0u, e.stats.forced);
}

TEST(RobotPlantAnalytic, coasting_into_the_steep_smooth_sign_near_zero_slip) {
  const Straight s = straight(0);
  const Errors e = drive(s, 0.0, 0.5);
  CHECK(std::fabs(e.vx_end) < 1e-5);  // stopped: below 1 cm/s the speed decays with the rate C beta
  CHECK(e.vx < 1e-6);
  CHECK(e.X < 1e-6);
  CHECK(e.lateral < 1e-12);
  // the large Jacobian near zero slip neither forces steps nor makes the control chatter
  CHECK_EQUAL(0u, e.stats.forced);
  CHECK(e.stats.rejected * 4 < e.stats.accepted);
}
