// One sample of the desired trajectory of the point of interest z_r and the heading theta_r.
#pragma once

#include <Eigen/Core>

namespace skid::trajectory {

/// p_r = (X_zr, Y_zr, theta_r) and its first and second time derivatives, plus the third derivative
/// of z_r (needed by the dynamic feedback linearization baseline, whose output has relative degree 3).
template <class S>
struct ReferenceSample {
  Eigen::Matrix<S, 3, 1> p;     ///< [m, m, rad]
  Eigen::Matrix<S, 3, 1> dp;    ///< [m/s, m/s, rad/s]
  Eigen::Matrix<S, 3, 1> ddp;   ///< [m/s^2, m/s^2, rad/s^2]
  Eigen::Matrix<S, 2, 1> dddz;  ///< third derivative of z_r [m/s^3]
};

/// A reference trajectory sampled at any time t >= 0 [s]. Implementations hold no heap memory and
/// sample() is allocation-free and const (it can be called at every Runge-Kutta stage, in any order).
template <class S>
class Trajectory {
 public:
  virtual ~Trajectory() = default;
  virtual ReferenceSample<S> sample(S t_s) const = 0;
  /// p_r alone, the same values as sample(t_s).p; a trajectory overrides it where that is cheaper than the
  /// whole sample (the simulation's tracking error at every plant step needs no derivatives).
  virtual Eigen::Matrix<S, 3, 1> pose(S t_s) const { return sample(t_s).p; }
};

}  // namespace skid::trajectory
