// The double <-> S boundary adapter around the fixed-point controllers: a run through the adapter is bit
// for bit the inner controller's own fixed-point run on the converted inputs, it follows the double
// controller to within the fixed-point rounding, and saturations inside (or at the conversion of the
// inputs) come back as ControlStatus::kSaturated with the inner controller's counts.
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/scalar_boundary_controller.hpp"
#include "math/fixed/q31_32.hpp"
#include "trajectory/polynomial_trajectory.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using control::ControlOutput;
using control::ControlStatus;
using control::ScalarBoundaryController;
using Q = math::fixed::Q31_32;

namespace {

/// A pseudo-closed-loop input sequence: the paper's polynomial reference and a state that circles around it.
struct Inputs {
  trajectory::ReferenceSample<double> ref;
  model::StateVector<double> x;
};

Inputs inputs_at(int k) {
  static trajectory::PolynomialTrajectory<double> traj;
  const double t = 0.002 * k;
  Inputs in{traj.sample(t), {}};
  const double th = in.ref.p[2] + 0.05 * std::sin(3.0 * t);
  in.x << in.ref.p[0] - 0.18 * std::cos(th) + 0.03 * std::sin(t), in.ref.p[1] - 0.18 * std::sin(th) - 0.02, th,
      2.9 + 0.3 * std::cos(t), -0.1 * std::sin(2.0 * t), in.ref.dp[2] + 0.2 * std::cos(5.0 * t);
  return in;
}

control::ControllerModel<double> model_double() { return {}; }

control::IolGains<double> paper_iol_gains() {
  control::IolGains<double> g;  // Table 2 (scenarios/paper-poly.yaml)
  g.Kp = Eigen::Matrix3d::Identity() * 40;
  g.K0 = Eigen::Matrix2d::Identity() * 40;
  g.k11 = 100;
  g.k12 = -10;
  g.k22 = 100;
  g.alpha1 = 2;
  g.alpha2 = 0;
  return g;
}

template <class Inner, class InnerD>
void check_adapter_against_inner_and_double(Inner& inner_for_adapter, Inner& inner_alone, InnerD& reference) {
  ScalarBoundaryController<Q> adapter(inner_for_adapter);
  const Inputs in0 = inputs_at(0);
  adapter.reset(in0.ref, in0.x);
  inner_alone.reset(adapter.to_inner(in0.ref), adapter.to_inner(in0.x));
  reference.reset(in0.ref, in0.x);
  double worst = 0;
  for (int k = 0; k < 3000; ++k) {
    const Inputs in = inputs_at(k);
    const ControlOutput<double> a = adapter.step(in.ref, in.x, 0.002);
    const ControlOutput<Q> b = inner_alone.step(adapter.to_inner(in.ref), adapter.to_inner(in.x), Q(0.002));
    const ControlOutput<double> d = reference.step(in.ref, in.x, 0.002);
    // Bit for bit: the adapter's double outputs are exactly the inner controller's words.
    if (Q(a.u[0]).raw() != b.u[0].raw() || Q(a.u[1]).raw() != b.u[1].raw()) FAIL("adapter differs from inner run");
    if (Q(adapter.state()[0]).raw() != inner_alone.state()[0].raw()) FAIL("adapter state differs");
    CHECK(a.status == b.status);
    // Against double: the fixed-point rounding only (docs/fixed-point.md, "Accuracy").
    for (int j = 0; j < 2; ++j) {
      const double err = std::fabs(a.u[j] - d.u[j]);
      const double tol = 1e-6 * std::fabs(d.u[j]) + 1e-4;
      worst = std::fmax(worst, err / tol);
    }
  }
  CHECK(worst <= 1.0);
  LONGS_EQUAL(0, adapter.inner_events().total());
  LONGS_EQUAL(0, inner_alone.arithmetic_events().total());
}

}  // namespace

TEST_GROUP(ScalarBoundaryController){};

TEST(ScalarBoundaryController, IolThroughTheAdapterIsTheFixedPointRunBitForBit) {
  const auto cm = model_double().cast<Q>();
  const auto g = paper_iol_gains().cast<Q>();
  control::IolController<Q> a(cm, g), b(cm, g);
  control::IolController<double> d(model_double(), paper_iol_gains());
  check_adapter_against_inner_and_double(a, b, d);
}

TEST(ScalarBoundaryController, DflThroughTheAdapterIsTheFixedPointRunBitForBit) {
  const auto cm = model_double().cast<Q>();
  const auto g = control::dfl_gains_polynomial_path<double>().cast<Q>();
  control::DflController<Q> a(cm, g), b(cm, g);
  control::DflController<double> d(model_double(), control::dfl_gains_polynomial_path<double>());
  check_adapter_against_inner_and_double(a, b, d);
}

TEST(ScalarBoundaryController, InitialStateAndEvaluateCrossTheBoundary) {
  control::DflController<Q> inner(model_double().cast<Q>(), control::dfl_gains_polynomial_path<double>().cast<Q>());
  ScalarBoundaryController<Q> adapter(inner);
  LONGS_EQUAL(1, adapter.state_dim());
  CHECK(adapter.kind() == control::ControllerKind::kDfl);
  const Inputs in = inputs_at(100);
  adapter.reset(in.ref, in.x);
  const Q xi0 = inner.initial_state(adapter.to_inner(in.ref), adapter.to_inner(in.x))[0];
  CHECK(Q(adapter.state()[0]) == xi0);
  control::TrackingController<double>::State dot;
  const ControlOutput<double> out = adapter.evaluate(in.ref, in.x, adapter.state(), &dot);
  control::TrackingController<Q>::State dot_q;
  const ControlOutput<Q> out_q =
      inner.evaluate(adapter.to_inner(in.ref), adapter.to_inner(in.x), adapter.to_inner(adapter.state()), &dot_q);
  CHECK(Q(out.u[1]) == out_q.u[1]);
  CHECK(Q(dot[0]) == dot_q[0]);
}

TEST(ScalarBoundaryController, SaturationsInsideAndAtTheBoundaryAreReported) {
  control::IolController<Q> inner(model_double().cast<Q>(), paper_iol_gains().cast<Q>());
  ScalarBoundaryController<Q> adapter(inner);
  Inputs in = inputs_at(10);
  LONGS_EQUAL(static_cast<long>(ControlStatus::kOk), static_cast<long>(adapter.step(in.ref, in.x, 0.002).status));
  // A position error of 1e8 m: Kp p_tilde = 4e9 leaves the range inside the law.
  in.x[0] += 1e8;
  const ControlOutput<double> inside = adapter.step(in.ref, in.x, 0.002);
  CHECK(inside.status == ControlStatus::kSaturated);
  const std::uint32_t after_inside = adapter.inner_events().saturations;
  CHECK(after_inside > 0);
  // A position beyond the format (3e9 m) saturates at the conversion already.
  in.x[0] = 3e9;
  CHECK(adapter.step(in.ref, in.x, 0.002).status == ControlStatus::kSaturated);
  CHECK(adapter.inner_events().saturations > after_inside);
  // Back inside: ok again, the counts stay.
  in = inputs_at(10);
  CHECK(adapter.step(in.ref, in.x, 0.002).status == ControlStatus::kOk);
  CHECK(adapter.inner_events().saturations > after_inside);
}

TEST(ScalarBoundaryController, FloatControllersCrossTheSameBoundary) {
  // The adapter is not specific to fixed point: a float IOL behind it is the float IOL run on its own.
  const auto cm = model_double().cast<float>();
  const auto g = paper_iol_gains().cast<float>();
  control::IolController<float> inner(cm, g), alone(cm, g);
  ScalarBoundaryController<float> adapter(inner);
  for (int k = 0; k < 200; ++k) {
    const Inputs in = inputs_at(k);
    const ControlOutput<double> a = adapter.step(in.ref, in.x, 0.002);
    const ControlOutput<float> b = alone.step(adapter.to_inner(in.ref), adapter.to_inner(in.x), 0.002f);
    CHECK(static_cast<float>(a.u[0]) == b.u[0]);
    CHECK(static_cast<float>(a.u[1]) == b.u[1]);
  }
  LONGS_EQUAL(0, adapter.inner_events().total());
}
