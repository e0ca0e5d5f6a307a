// CSV logs of a run. Two files, split by who knows the values, so that the host-in-the-loop
// processes each write their own half and every mode produces the same pair:
//   <stem>.control.csv  - the controller's view: measured state, reference, errors, e, y, eta, u, torque commands
//                         (firmware/boards/linux/csv/control_log.hpp, shared with skid-fw);
//   <stem>.plant.csv    - the plant's truth: true state and pose error, delivered torques, (F1, F2), mu and f_r.
// Numbers are printed with std::to_chars (locale-independent, deterministic), 10 significant digits.
#pragma once

#include <string>

#include "csv/control_log.hpp"
#include "csv/csv_file.hpp"
#include "sim/run.hpp"

namespace skid::sim {

void write_plant_header(csv::File& f);
/// path_distance_m: distance from z to the reference path (the last column, after the original ones).
void write_plant_row(csv::File& f, double t_s, const State& truth, const Eigen::Vector3d& p_tilde,
                     const model::WheelTorques<double>& applied, const Input& u_applied, const FrictionAt& friction,
                     double path_distance_m);

/// Observer writing both files of a run.
class CsvRunLogger final : public RunObserver {
 public:
  CsvRunLogger(const model::VehicleParams<double>& vehicle, csv::File& control, csv::File& plant)
      : vehicle_(vehicle), control_(control), plant_(plant) {}
  void on_sample(const RunSample& s) override;
  void on_plant_only(const RunSample& s) override;

 private:
  model::VehicleParams<double> vehicle_;
  csv::File& control_;
  csv::File& plant_;
};

}  // namespace skid::sim
