// The controller's half of a run's CSV logs, <stem>.control.csv: what the controller measured, the reference,
// errors, e, y, eta, u and the torque commands (the plant's half is sim_host/io/csv_log.hpp). Written by skid-fw
// from the control node's cycle records and by the simulator from its samples, with the same columns and the
// same writer, so that the in-process run and the host-in-the-loop run give the same bytes.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "app/control_node.hpp"
#include "control/tracking_controller.hpp"
#include "csv/csv_file.hpp"
#include "model/input_map.hpp"
#include "model/vehicle_params.hpp"
#include "model/vehicle_state.hpp"
#include "trajectory/reference_sample.hpp"

namespace skid::csv {

void write_control_header(File& f);

/// The envelope's columns, after the original ones (docs/envelope.md): the reference time s and its rate, the
/// (F1, F2) the allocation gave and its limit flags (bits of control::LimitFlags::bits()).
struct EnvelopeColumns {
  double s_s = 0;
  double sdot = 1;
  Eigen::Vector2d u_achieved = Eigen::Vector2d::Zero();
  std::uint8_t limit_flags = 0;
};

/// p_tilde: the pose error (8) of the measured state against the reference the controller was given.
void write_control_row(File& f, double t_s, const trajectory::ReferenceSample<double>& ref,
                       const model::StateVector<double>& measured, const Eigen::Vector3d& p_tilde,
                       const control::ControlOutput<double>& c, const model::WheelTorques<double>& torque_command,
                       const EnvelopeColumns& envelope);

/// Writes every log_every-th cycle of a control node and keeps the peaks of |F1|, |F2| as allocated (what the
/// drives were given within their envelope, not the controller's demand).
class ControlLog final : public app::CycleObserver {
 public:
  ControlLog(const model::VehicleParams<double>& vehicle, File& f, std::uint64_t log_every)
      : vehicle_(vehicle), f_(f), log_every_(log_every) {}
  void on_cycle(const app::CycleRecord& r) override;
  double peak_abs_F1_n() const { return peak_F1_; }
  double peak_abs_F2_nm() const { return peak_F2_; }

 private:
  model::VehicleParams<double> vehicle_;
  File& f_;
  std::uint64_t log_every_;
  double peak_F1_ = 0, peak_F2_ = 0;
};

}  // namespace skid::csv
