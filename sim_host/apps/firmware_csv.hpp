// The plant's half of a firmware-mode run written by skid-plant: <stem>.plant.csv from the emulated robot's
// samples, with the same writer and columns as skid-sim (io/csv_log.hpp), so that the in-process run and the
// two-process run give the same bytes. (skid-fw writes the control half: csv/control_log.hpp.)
#pragma once

#include "csv/csv_file.hpp"
#include "emu/robot_emulator.hpp"
#include "io/csv_log.hpp"

namespace skid::sim {

class PlantCsvObserver final : public emu::PlantObserver {
 public:
  explicit PlantCsvObserver(csv::File& f) : f_(f) {}
  void on_plant_sample(const emu::PlantSample& s) override {
    write_plant_row(f_, s.t_s, s.truth, s.p_tilde, s.torque_applied, s.u_applied, s.friction, s.path_distance_m);
  }

 private:
  csv::File& f_;
};

}  // namespace skid::sim
