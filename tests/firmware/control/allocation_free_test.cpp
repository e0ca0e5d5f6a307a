// The control steps of all three controllers, and the trajectory sampling that feeds them, perform no
// heap allocation, in double, float and the fixed-point Q31.32 (also through the double <-> fixed boundary
// adapter the control node can hold). Two independent guards: the interposed malloc counter (tests/support/allocation_counter)
// and Eigen's EIGEN_RUNTIME_NO_MALLOC check, armed for the code instantiated in this translation unit.
#define EIGEN_RUNTIME_NO_MALLOC
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <memory>

#include <Eigen/Core>

#include "control/backstepping_controller.hpp"
#include "control/dfl_controller.hpp"
#include "control/iol_controller.hpp"
#include "control/reference_governor.hpp"
#include "control/scalar_boundary_controller.hpp"
#include "control/wheel_allocation.hpp"
#include "math/fixed/q31_32.hpp"
#include "support/allocation_counter.hpp"
#include "trajectory/any_trajectory.hpp"

#include <CppUTest/TestHarness.h>

namespace {

/// The interposed-malloc counter plus Eigen's own check for the code instantiated here.
struct Guard {
  Guard() { Eigen::internal::set_is_malloc_allowed(false); }
  ~Guard() { Eigen::internal::set_is_malloc_allowed(true); }
  long count() const { return counter.count(); }
  skid::test::AllocationGuard counter;
};

/// With envelope = true the firmware cycle's envelope code runs too: the reference time governor gives the
/// reference, the step gets the previous step's actuation (bounded, saturated every other step: the DFL's
/// back-calculation, the substitute's frozen adaptation, the IOL's outer-loop limits), and u is allocated to
/// the wheels in each priority mode.
template <class S>
long allocations_over_run(skid::control::TrackingController<S>& ctrl, const skid::trajectory::AnyTrajectory<S>& traj,
                          bool envelope = false) {
  namespace c = skid::control;
  skid::model::StateVector<S> x;
  x << S(0.1), S(-0.1), S(0.17), S(0.5), S(0.5), S(-2.2);
  ctrl.reset(traj.sample(S(0)), x);
  static c::ReferenceGovernor<S> governor;  // its table: not on the test's stack
  const skid::model::VehicleParams<S> vp{};
  const skid::model::MotorEnvelope<S> motor{};
  governor.init(c::GovernorConfig<S>{}, c::GovernorEnvelope<S>::of(vp, motor, S(0.9)), traj.get(), S(4), S(0.002));
  c::Actuation<S> act;
  act.bounded = envelope;
  c::AllocationConfig<S> alloc;
  const S cap[4] = {S(99.99), S(99.99), S(99.99), S(99.99)};
  long n = 0;
  {
    Guard g;
    for (int k = 0; k < 2000; ++k) {
      const S t = S(k) * S(0.002);
      const auto ref = envelope ? governor.update(t, x.template head<2>(), act.limits) : traj.sample(t);
      const auto out = envelope ? ctrl.step(ref, x, S(0.002), act) : ctrl.step(ref, x, S(0.002));
      if (envelope) {
        const S speed[4] = {x[3] * S(5), x[3] * S(-5), S(14), S(-16)};
        alloc.priority = static_cast<c::AllocationPriority>(k % 3);
        const c::Allocation<S> a = c::allocate(vp, c::wheel_bounds(motor, speed, cap), out.u[0], out.u[1], alloc);
        act.valid = true;
        act.u_commanded = out.u;
        act.u_achieved = k % 2 == 0 ? a.u : out.u;
        act.limits = k % 2 == 0 ? a.limits : c::LimitFlags{};
        act.limits.F1_high = act.limits.F1_high || k % 4 == 0;
      }
      typename skid::control::TrackingController<S>::State xc_dot;
      (void)ctrl.evaluate(ref, x, ctrl.state(), &xc_dot);
      x[0] += S(0.002) * x[3];  // keep the inputs moving
      x[5] = S(0.5) * x[5] + S(1e-4) * out.u[1] / (S(1) + (out.u[1] < S(0) ? -out.u[1] : out.u[1]));
    }
    n = g.count();
  }
  return n;
}

/// The three controllers' runs without allocation; envelope: with the envelope's step code (allocations_over_run).
template <class S>
void check_all_controllers(bool envelope = false) {
  static skid::trajectory::AnyTrajectory<S> traj;  // 26 kB: not on the test's stack
  skid::trajectory::TrajectoryConfig<S> cfg;
  cfg.type = skid::trajectory::TrajectoryKind::kPolynomial;
  CHECK(traj.init(cfg).ok());
  const skid::control::ControllerModel<S> model{};
  skid::control::IolController<S> iol(model, skid::control::IolGains<S>{});
  skid::control::IolGains<S> lateral_gains;
  lateral_gains.k_lateral = S(4);  // the lateral feedback's branch of the outer loop
  skid::control::IolController<S> iol_lateral(model, lateral_gains);
  skid::control::DflController<S> dfl(model, skid::control::DflGains<S>{});
  skid::control::BacksteppingController<S> bs(model, skid::control::BacksteppingGains<S>{});
  LONGS_EQUAL(0, allocations_over_run<S>(iol, traj, envelope));
  LONGS_EQUAL(0, allocations_over_run<S>(iol_lateral, traj, envelope));
  LONGS_EQUAL(0, allocations_over_run<S>(dfl, traj, envelope));
  LONGS_EQUAL(0, allocations_over_run<S>(bs, traj, envelope));
}

}  // namespace

TEST_GROUP(AllocationFree){};

TEST(AllocationFree, TheCounterSeesAnAllocation) {
  long n = 0;
  {
    Guard g;
    Eigen::internal::set_is_malloc_allowed(true);  // only the interposed counter is tested here
    auto p = std::make_unique<int>(3);
    n = g.count();
    CHECK(*p == 3);
  }
  CHECK(n >= 1);
}

TEST(AllocationFree, ControlStepsInDouble) { check_all_controllers<double>(); }

TEST(AllocationFree, ControlStepsInFloat) { check_all_controllers<float>(); }

TEST(AllocationFree, ControlStepsInFixedPoint) { check_all_controllers<skid::math::fixed::Q31_32>(); }

TEST(AllocationFree, EnvelopeStepsInDouble) { check_all_controllers<double>(true); }

TEST(AllocationFree, EnvelopeStepsInFloat) { check_all_controllers<float>(true); }

TEST(AllocationFree, EnvelopeStepsInFixedPoint) { check_all_controllers<skid::math::fixed::Q31_32>(true); }

TEST(AllocationFree, FixedPointControllersBehindTheDoubleBoundary) {
  using Q = skid::math::fixed::Q31_32;
  static skid::trajectory::AnyTrajectory<double> traj;
  skid::trajectory::TrajectoryConfig<double> cfg;
  cfg.type = skid::trajectory::TrajectoryKind::kPolynomial;
  CHECK(traj.init(cfg).ok());
  const skid::control::ControllerModel<Q> model{};
  skid::control::IolController<Q> iol(model, skid::control::IolGains<Q>{});
  skid::control::DflController<Q> dfl(model, skid::control::DflGains<Q>{});
  skid::control::BacksteppingController<Q> bs(model, skid::control::BacksteppingGains<Q>{});
  skid::control::ScalarBoundaryController<Q> a(iol), b(dfl), c(bs);
  LONGS_EQUAL(0, allocations_over_run<double>(a, traj));
  LONGS_EQUAL(0, allocations_over_run<double>(b, traj));
  LONGS_EQUAL(0, allocations_over_run<double>(c, traj));
}
