#include "io/csv_log.hpp"

#include "model/rigid_body_dynamics.hpp"

namespace skid::sim {

void write_plant_header(csv::File& f) {
  f.header(
      "t_s,X_m,Y_m,theta_rad,vx_mps,vy_mps,omega_radps,ptilde_x_m,ptilde_y_m,ptilde_theta_rad,"
      "torque_1_nm,torque_2_nm,torque_3_nm,torque_4_nm,F1_n,F2_nm,mu,fr,path_distance_m");
}

void write_plant_row(csv::File& f, double t_s, const State& x, const Eigen::Vector3d& pt,
                     const model::WheelTorques<double>& applied, const Input& u, const FrictionAt& fr,
                     double path_distance_m) {
  f.field(t_s);
  for (int i = 0; i < 6; ++i) f.field(x[i]);
  for (int i = 0; i < 3; ++i) f.field(pt[i]);
  for (double v : applied.nm) f.field(v);
  f.field(u[0]);
  f.field(u[1]);
  f.field(fr.mu);
  f.field(fr.fr);
  f.field(path_distance_m);
  f.end_row();
}

void CsvRunLogger::on_sample(const RunSample& s) {
  const Eigen::Vector3d pt_measured = model::point_pose(vehicle_, s.measured) - s.ref.p;
  csv::write_control_row(control_, s.t_s, s.ref, s.measured, pt_measured, s.control, s.torque_command,
                         csv::EnvelopeColumns{s.s_s, s.sdot, s.u_achieved, s.limits.bits()});
  on_plant_only(s);
}

void CsvRunLogger::on_plant_only(const RunSample& s) {
  write_plant_row(plant_, s.t_s, s.truth, s.p_tilde, s.torque_applied, s.u_applied, s.friction, s.path_distance_m);
}

}  // namespace skid::sim
