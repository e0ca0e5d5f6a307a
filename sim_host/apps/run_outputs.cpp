#include "apps/run_outputs.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "io/csv_log.hpp"
#include "sim/controller_factory.hpp"

namespace skid::sim {

NamedRun run_one(const Scenario& sc, control::ControllerKind kind, Mode mode, const std::string& out_dir) {
  NamedRun nr{sc.robot.name, kind, mode, {}, {}, {}};
  auto ctrl = make_controller(sc, kind);
  if (out_dir.empty()) {
    nr.result = run_scenario(sc, mode, *ctrl, nullptr);
    return nr;
  }
  const std::string stem = out_dir + "/" + sc.robot.name + "_" + control::to_string(kind) + "_" + to_string(mode);
  nr.control_csv = stem + ".control.csv";
  nr.plant_csv = stem + ".plant.csv";
  csv::File cf, pf;
  if (!cf.open(nr.control_csv)) throw std::runtime_error(nr.control_csv + ": " + std::strerror(errno));
  if (!pf.open(nr.plant_csv)) throw std::runtime_error(nr.plant_csv + ": " + std::strerror(errno));
  write_control_header(cf);
  write_plant_header(pf);
  CsvRunLogger logger(sc.robot.vehicle, cf, pf);
  nr.result = run_scenario(sc, mode, *ctrl, &logger);
  if (!cf.close()) throw std::runtime_error(nr.control_csv + ": write error");
  if (!pf.close()) throw std::runtime_error(nr.plant_csv + ": write error");
  return nr;
}

std::vector<double> sweep_rates_hz(double substep_s) {
  const double base = 1.0 / substep_s;
  std::vector<double> rates;
  for (int n : {1, 2, 4, 5, 8, 10, 20, 25, 40, 50, 100, 200, 250, 400, 500, 1000}) rates.push_back(base / n);
  return rates;
}

RateSweep lowest_stable_rate(const Scenario& sc, control::ControllerKind kind) {
  RateSweep sweep;
  for (double rate : sweep_rates_hz(sc.timing.substep_s)) {
    Scenario s = sc;
    s.robot.timing.rate_hz = rate;
    s.robot.motor.enabled = false;  // isolate the effect of the rate (docs/reproduction.md)
    auto ctrl = make_controller(s, kind);
    const RunResult r = run_scenario(s, Mode::kFirmware, *ctrl, nullptr);
    if (!r.completed) {
      sweep.failure_below = std::to_string(static_cast<int>(std::lround(rate))) + " Hz: " + r.failure;
      break;
    }
    sweep.lowest_hz = rate;
    sweep.at_lowest = r;
  }
  return sweep;
}

}  // namespace skid::sim
