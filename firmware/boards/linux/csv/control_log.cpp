#include "csv/control_log.hpp"

#include <algorithm>
#include <cmath>

#include "model/rigid_body_dynamics.hpp"

namespace skid::csv {

void write_control_header(File& f) {
  f.header(
      "t_s,X_m,Y_m,theta_rad,Xz_m,Yz_m,Xzr_m,Yzr_m,theta_r_rad,ptilde_x_m,ptilde_y_m,ptilde_theta_rad,"
      "vx_mps,vy_mps,omega_radps,e1_mps,e2_radps,e3_mps,y1,y2,eta_mps,F1_n,F2_nm,"
      "torque_cmd_1_nm,torque_cmd_2_nm,torque_cmd_3_nm,torque_cmd_4_nm,status,"
      "s_s,sdot,F1_achieved_n,F2_achieved_nm,limit_flags");
}

void write_control_row(File& f, double t_s, const trajectory::ReferenceSample<double>& ref,
                       const model::StateVector<double>& x, const Eigen::Vector3d& pt,
                       const control::ControlOutput<double>& c, const model::WheelTorques<double>& tc,
                       const EnvelopeColumns& env) {
  f.field(t_s);
  f.field(x[0]);
  f.field(x[1]);
  f.field(x[2]);
  const Eigen::Vector3d z = pt + ref.p;
  f.field(z[0]);
  f.field(z[1]);
  f.field(ref.p[0]);
  f.field(ref.p[1]);
  f.field(ref.p[2]);
  for (int i = 0; i < 3; ++i) f.field(pt[i]);
  for (int i = 3; i < 6; ++i) f.field(x[i]);
  for (int i = 0; i < 3; ++i) f.field(c.e[i]);
  f.field(c.y[0]);
  f.field(c.y[1]);
  f.field(c.eta);
  f.field(c.u[0]);
  f.field(c.u[1]);
  for (double v : tc.nm) f.field(v);
  f.field(control::to_string(c.status));
  f.field(env.s_s);
  f.field(env.sdot);
  f.field(env.u_achieved[0]);
  f.field(env.u_achieved[1]);
  f.field(static_cast<double>(env.limit_flags));
  f.end_row();
}

void ControlLog::on_cycle(const app::CycleRecord& r) {
  if (!r.final) {
    peak_F1_ = std::max(peak_F1_, std::fabs(r.u_achieved[0]));
    peak_F2_ = std::max(peak_F2_, std::fabs(r.u_achieved[1]));
  }
  if (r.k % log_every_ != 0 && !r.stop) return;  // every n-th cycle, and the final record of a run stopped early
  const Eigen::Vector3d pt_measured = model::point_pose(vehicle_, r.measured) - r.ref.p;  // eq. (8)
  write_control_row(f_, r.t_s, r.ref, r.measured, pt_measured, r.control, r.torque_command,
                    EnvelopeColumns{r.s_s, r.sdot, r.u_achieved, r.limits.bits()});
}

}  // namespace skid::csv
