// Firmware mode's plant integrators side by side (figures only, no thresholds; bench/run-bench prints them):
//   1. accuracy: for every built-in scenario and controller the torque targets of a firmware-mode run are recorded
//      per control period, then replayed open loop into the robot plant with each integrator; the truth error is
//      the largest difference at the period boundaries to the replay with fixed-step RK4 at 1e-5 s (position |dX,
//      dY|, heading, body speeds, yaw rate), with the steps, rejected steps and right-hand side evaluations per
//      period and the plant's CPU time;
//   2. speed: whole firmware-mode runs (control node + emulated robot on the in-memory bus, one thread): simulated
//      seconds per CPU second of the thread ("x real time per core") for paper-poly and the longer yard loop.
//   3. the truth error in closed loop: whole firmware-mode runs with each integrator against the same run with RK4 at
//      1e-5 s (the controller reacting to each integrator's states), largest difference at the period boundaries.
//   4. with --growth NAME CONTROLLER, alone: how the open-loop replay's difference to the reference grows, the time
//      at which it first exceeds each decade from 1e-7 to 1e-2 (largest state component) for RK4 at 1e-4 s and
//      dopri5 at 1 and 0.01 times the scenario's tolerance, with RK4's difference at that time (an unstable replay
//      grows both alike, and the ratio is the integrators' local errors).
//   plant_integrator_bench [--scenarios DIR] [--tol-scan] [--closed-loop-only] [--repeat N]
//                          [--growth NAME CONTROLLER]
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "lockstep_harness.hpp"
#include "plant/robot_plant.hpp"
#include "scenario/scenario_parser.hpp"

using namespace skid;

namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Recording {
  double period_s = 0;
  std::vector<model::WheelTorques<double>> targets;  ///< over [t_k, t_{k+1}], k = 0..K-1
};

/// The torque targets the plant held in each period of a firmware-mode run of sc.
Recording record_targets(const sim::Scenario& sc, control::ControllerKind kind) {
  bench::LockstepHarness h(sc, kind);
  Recording rec;
  rec.period_s = static_cast<double>(h.config().period_us) * 1e-6;
  std::uint64_t k = 0;
  h.set_robot_hook([&](const emu::RobotEmulator& robot) {
    if (robot.started() && robot.cycle() != k) {
      k = robot.cycle();
      rec.targets.push_back(robot.robot().torque_targets());
    }
  });
  h.run();
  return rec;
}

struct Replay {
  std::vector<sim::State> at_boundaries;
  sim::AdaptiveStats stats;
  double cpu_s = 0;
  bool finite = true;
};

Replay replay(const sim::Scenario& sc, const Recording& rec, const sim::RobotPlantConfig& cfg) {
  const sim::Plant plant(sc.plant.vehicle, sc.plant.beta, sc.terrain);
  sim::RobotPlant robot(plant, cfg, sc.initial_state);
  Replay r;
  r.at_boundaries.reserve(rec.targets.size());
  const double t0 = thread_cpu_s();
  for (const auto& tq : rec.targets) {
    robot.set_torque_targets(tq);
    robot.advance_period(rec.period_s, [](double, double, const sim::State&) { return true; });
    r.at_boundaries.push_back(robot.state());
    if (!robot.state().allFinite()) {
      r.finite = false;
      break;
    }
  }
  r.cpu_s = thread_cpu_s() - t0;
  r.stats = robot.integration_stats();
  return r;
}

struct TruthError {
  double position_m = 0, theta_rad = 0, speed_mps = 0, omega_radps = 0;
};

TruthError truth_error(const Replay& a, const Replay& ref) {
  TruthError e;
  const std::size_t n = std::min(a.at_boundaries.size(), ref.at_boundaries.size());
  for (std::size_t k = 0; k < n; ++k) {
    const sim::State d = a.at_boundaries[k] - ref.at_boundaries[k];
    e.position_m = std::max(e.position_m, std::hypot(d[model::kX], d[model::kY]));
    e.theta_rad = std::max(e.theta_rad, std::fabs(d[model::kTheta]));
    e.speed_mps = std::max(e.speed_mps, std::max(std::fabs(d[model::kVx]), std::fabs(d[model::kVy])));
    e.omega_radps = std::max(e.omega_radps, std::fabs(d[model::kOmega]));
  }
  if (!a.finite) e.position_m = e.theta_rad = e.speed_mps = e.omega_radps = INFINITY;
  return e;
}

sim::RobotPlantConfig rk4(const sim::Scenario& sc, double substep_s) {
  sim::RobotPlantConfig c = sim::robot_plant_config(sc);
  c.integrator = sim::PlantIntegrator::kRk4;
  c.substep_s = substep_s;
  return c;
}

sim::RobotPlantConfig dopri5(const sim::Scenario& sc, double tol_scale) {
  sim::RobotPlantConfig c = sim::robot_plant_config(sc);
  c.integrator = sim::PlantIntegrator::kDopri5;
  c.tolerance = sim::AdaptiveTolerance{sc.plant.rel_tol * tol_scale, sc.plant.abs_tol};
  for (double& a : c.tolerance.abs_tol) a *= tol_scale;
  return c;
}

/// Largest state component of the difference between a and ref at period boundary k.
double largest_difference(const Replay& a, const Replay& ref, std::size_t k) {
  return (a.at_boundaries[k] - ref.at_boundaries[k]).cwiseAbs().maxCoeff();
}

/// Item 4 of the file comment: the times at which each integrator's replay first differs from RK4 at 1e-5 s by more
/// than each decade.
void print_growth(const sim::Scenario& sc, control::ControllerKind kind) {
  const Recording rec = record_targets(sc, kind);
  const Replay ref = replay(sc, rec, rk4(sc, 1e-5));
  const Replay r4 = replay(sc, rec, rk4(sc, 1e-4));
  std::printf("Growth of the open-loop replay's difference to RK4 at 1e-5 s, %s / %s (largest state component)\n",
              sc.robot.name, control::to_string(kind));
  const std::size_t n = std::min(ref.at_boundaries.size(), r4.at_boundaries.size());
  const auto print_row_of = [&](const char* label, const Replay& r) {
    std::printf("  %-16s", label);
    double threshold = 1e-7;
    for (std::size_t k = 0; k < std::min(n, r.at_boundaries.size()) && threshold < 2e-2; ++k) {
      const double d = largest_difference(r, ref, k);
      if (d <= threshold) continue;
      std::printf("  > %.0e at %6.2f s (rk4 1e-4 s %.1e)", threshold, rec.period_s * static_cast<double>(k + 1),
                  largest_difference(r4, ref, k));
      threshold *= 10;
    }
    std::printf("\n");
  };
  print_row_of("rk4 1e-4 s", r4);
  print_row_of("dopri5", replay(sc, rec, dopri5(sc, 1)));
  print_row_of("dopri5 tol x0.01", replay(sc, rec, dopri5(sc, 1e-2)));
}

void print_row(const char* label, const TruthError& e, const Replay& r, double sim_s) {
  const double periods = static_cast<double>(std::max<std::uint64_t>(1, r.stats.periods));
  std::printf("    %-16s |dp| %9.2e m  dtheta %9.2e rad  dv %9.2e m/s  domega %9.2e rad/s", label, e.position_m,
              e.theta_rad, e.speed_mps, e.omega_radps);
  if (r.stats.periods > 0)
    std::printf("  steps/period %.2f  rejected/period %.3f  f-evals/period %.1f", static_cast<double>(r.stats.accepted) / periods,
                static_cast<double>(r.stats.rejected) / periods, static_cast<double>(r.stats.rhs_evals) / periods);
  std::printf("  plant %.0fx real time\n", sim_s / r.cpu_s);
}

/// The plant's state at every period boundary of a closed-loop firmware-mode run of sc (the controller reacting to
/// the integrator's own states), with the integrator's counters.
Replay closed_loop(sim::Scenario sc, control::ControllerKind kind, sim::PlantIntegrator integrator, double substep_s) {
  sc.plant.integrator = integrator;
  sc.timing.substep_s = substep_s;
  bench::LockstepHarness h(sc, kind);
  Replay r;
  std::uint64_t k = 0;
  h.set_robot_hook([&](const emu::RobotEmulator& robot) {
    if (robot.started() && robot.cycle() != k) {
      k = robot.cycle();
      r.at_boundaries.push_back(robot.robot().state());
      if (!robot.robot().state().allFinite()) r.finite = false;
    }
  });
  const double t0 = thread_cpu_s();
  h.run();
  r.cpu_s = thread_cpu_s() - t0;
  r.stats = h.robot().robot().integration_stats();
  return r;
}

/// Firmware-mode runs of sc with integrator cfg: simulated seconds per CPU second of this thread (best of n).
double firmware_speed(sim::Scenario sc, control::ControllerKind kind, sim::PlantIntegrator integrator, int n,
                      sim::AdaptiveStats* stats) {
  sc.plant.integrator = integrator;
  double best = 0;
  for (int i = 0; i < n; ++i) {
    bench::LockstepHarness h(sc, kind);
    const double t0 = thread_cpu_s();
    h.run();
    const double cpu = thread_cpu_s() - t0;
    best = std::max(best, sc.robot.duration_s / cpu);
    if (stats != nullptr) *stats = h.robot().robot().integration_stats();
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = SKID_SOURCE_DIR "/scenarios";
  bool scan = false, open_loop = true;
  int repeat = 5;
  const char* growth_name = nullptr;
  const char* growth_controller = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--scenarios") == 0 && i + 1 < argc) dir = argv[++i];
    else if (std::strcmp(argv[i], "--tol-scan") == 0) scan = true;
    else if (std::strcmp(argv[i], "--closed-loop-only") == 0) open_loop = false;
    else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--growth") == 0 && i + 2 < argc) {
      growth_name = argv[++i];
      growth_controller = argv[++i];
    }
  }
  if (growth_name != nullptr) {
    control::ControllerKind kind{};
    if (!control::parse_controller_kind(growth_controller, kind)) {
      std::fprintf(stderr, "plant_integrator_bench: --growth: controller '%s' is not one of iol, dfl, backstepping\n",
                   growth_controller);
      return 2;
    }
    try {
      print_growth(sim::load_scenario(dir + "/" + growth_name + ".yaml"), kind);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "plant_integrator_bench: --growth: %s\n", e.what());
      return 2;
    }
    return 0;
  }
  const char* names[] = {"paper-circle-w1", "paper-circle-w2", "paper-circle-w3", "paper-poly", "paper-sine",
                         "example-yard-loop"};
  const control::ControllerKind kinds[] = {control::ControllerKind::kIol, control::ControllerKind::kDfl,
                                           control::ControllerKind::kBackstepping};

  if (open_loop) std::printf("Truth error of the plant integrators, open-loop replay of each run's torque targets, against RK4 at "
              "1e-5 s (largest difference at the period boundaries)\n");
  for (const char* name : names) {
    if (!open_loop) break;
    const sim::Scenario sc = sim::load_scenario(dir + "/" + name + ".yaml");
    for (auto kind : kinds) {
      const Recording rec = record_targets(sc, kind);
      const double sim_s = rec.period_s * static_cast<double>(rec.targets.size());
      std::printf("  %s / %s (%zu periods of %.0f us, motors %s)\n", name, control::to_string(kind), rec.targets.size(),
                  rec.period_s * 1e6, sc.robot.motor.enabled ? "limited" : "unlimited");
      const Replay ref = replay(sc, rec, rk4(sc, 1e-5));
      const Replay today = replay(sc, rec, rk4(sc, 1e-4));
      print_row("rk4 1e-4 s", truth_error(today, ref), today, sim_s);
      const std::vector<double> scales = scan ? std::vector<double>{1e-2, 1e-1, 1, 10, 100, 1000} : std::vector<double>{1};
      for (double s : scales) {
        const Replay dp = replay(sc, rec, dopri5(sc, s));
        char label[32];
        std::snprintf(label, sizeof label, s == 1 ? "dopri5" : "dopri5 tol x%g", s);
        print_row(label, truth_error(dp, ref), dp, sim_s);
      }
    }
  }

  std::printf("\nTruth error in closed loop: whole firmware-mode runs, the plant's state at the period boundaries "
              "against the same run with RK4 at 1e-5 s (largest difference)\n");
  for (const char* name : names) {
    const sim::Scenario sc = sim::load_scenario(dir + "/" + name + ".yaml");
    for (auto kind : kinds) {
      std::printf("  %s / %s\n", name, control::to_string(kind));
      const Replay ref = closed_loop(sc, kind, sim::PlantIntegrator::kRk4, 1e-5);
      const Replay today = closed_loop(sc, kind, sim::PlantIntegrator::kRk4, 1e-4);
      const Replay dp = closed_loop(sc, kind, sim::PlantIntegrator::kDopri5, sc.timing.substep_s);
      const double sim_s = sc.robot.duration_s;
      print_row("rk4 1e-4 s", truth_error(today, ref), today, sim_s);
      print_row("dopri5", truth_error(dp, ref), dp, sim_s);
    }
  }

  std::printf("\nFirmware mode, whole runs (control node + emulated robot + in-memory bus, one thread), simulated s per "
              "CPU s, best of %d\n", repeat);
  for (const char* name : {"paper-poly", "example-yard-loop"}) {
    const sim::Scenario sc = sim::load_scenario(dir + "/" + name + ".yaml");
    for (auto kind : kinds) {
      sim::AdaptiveStats st;
      const double a = firmware_speed(sc, kind, sim::PlantIntegrator::kRk4, repeat, nullptr);
      const double b = firmware_speed(sc, kind, sim::PlantIntegrator::kDopri5, repeat, &st);
      const double periods = static_cast<double>(std::max<std::uint64_t>(1, st.periods));
      std::printf("  %-18s %-13s rk4 1e-4: %7.0fx   dopri5: %7.0fx real time  (%.2f steps, %.3f rejected per period)\n",
                  name, control::to_string(kind), a, b, static_cast<double>(st.accepted) / periods,
                  static_cast<double>(st.rejected) / periods);
    }
  }
  return 0;
}
