// Runs N control steps of one controller; bench/run-bench runs it under callgrind for two N and divides
// the difference of the instruction counts by the difference of N (instructions per step, set-up excluded).
//   control_step_count iol|dfl|backstepping double|float|fixed N
#include <cstdio>
#include <cstdlib>
#include <string>

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "math/fixed/q31_32.hpp"
#include "trajectory/polynomial_trajectory.hpp"

namespace {

template <class S, class C, class G>
double run(long n) {
  using namespace skid;
  trajectory::PolynomialTrajectory<S> traj;
  traj.init(trajectory::PolynomialConfig<S>{});
  C ctrl(control::ControllerModel<S>{}, G{});
  model::StateVector<S> x;
  x << S(0.1), S(-0.1), S(0.17), S(0.5), S(0.5), S(-2.2);
  const auto ref = traj.sample(S(1));
  ctrl.reset(ref, x);
  double acc = 0;
  for (long i = 0; i < n; ++i) acc += static_cast<double>(ctrl.step(ref, x, S(0.002)).u[0]);
  return acc;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skid::control;
  using Q = skid::math::fixed::Q31_32;
  if (argc != 4) {
    std::fprintf(stderr, "usage: control_step_count iol|dfl|backstepping double|float|fixed N\n");
    return 2;
  }
  const std::string c = argv[1], s = argv[2];
  const long n = std::atol(argv[3]);
  double r = 0;
  if (c == "iol" && s == "double") r = run<double, IolController<double>, IolGains<double>>(n);
  else if (c == "iol" && s == "float") r = run<float, IolController<float>, IolGains<float>>(n);
  else if (c == "dfl" && s == "double") r = run<double, DflController<double>, DflGains<double>>(n);
  else if (c == "dfl" && s == "float") r = run<float, DflController<float>, DflGains<float>>(n);
  else if (c == "backstepping" && s == "double") r = run<double, BacksteppingController<double>, BacksteppingGains<double>>(n);
  else if (c == "backstepping" && s == "float") r = run<float, BacksteppingController<float>, BacksteppingGains<float>>(n);
  else if (c == "iol" && s == "fixed") r = run<Q, IolController<Q>, IolGains<Q>>(n);
  else if (c == "dfl" && s == "fixed") r = run<Q, DflController<Q>, DflGains<Q>>(n);
  else if (c == "backstepping" && s == "fixed") r = run<Q, BacksteppingController<Q>, BacksteppingGains<Q>>(n);
  else {
    std::fprintf(stderr, "control_step_count: unknown controller or scalar\n");
    return 2;
  }
  std::printf("%g\n", r);
  return 0;
}
