// Tangent heading (heading.hpp): analytic theta_dot and theta_ddot against closed forms, and the table's
// unwrapping.
#include <cmath>

#include "math/scalar_math.hpp"
#include "trajectory/heading.hpp"
#include "trajectory_test_support.hpp"

using skid::trajectory::HeadingTable;
using skid::trajectory::PathDerivatives;
using skid::trajectory::TangentHeading;
using skid::trajectory::tangent_heading;

TEST_GROUP(Heading){};

// Parabola X = t, Y = t^2: theta = atan(2t), theta_dot = 2/(1+4t^2), theta_ddot = -16 t/(1+4t^2)^2.
TEST(Heading, ParabolaMatchesClosedForm) {
  for (const double t : {-1.5, -0.2, 0.0, 0.3, 2.0}) {
    PathDerivatives<double> d;
    d.dz << 1.0, 2.0 * t;
    d.ddz << 0.0, 2.0;
    d.dddz << 0.0, 0.0;
    const TangentHeading<double> h = tangent_heading(d);
    const double q = 1.0 + 4.0 * t * t;
    DOUBLES_EQUAL(std::atan(2.0 * t), h.theta_raw_rad, 1e-15);
    DOUBLES_EQUAL(2.0 / q, h.dtheta_radps, 1e-14);
    DOUBLES_EQUAL(-16.0 * t / (q * q), h.ddtheta_radps2, 1e-14);
  }
}

// Circle traversed with a time-varying rate phi(t) = t^2: z = (cos phi, sin phi), tangent heading
// phi + pi/2, so theta_dot = 2t and theta_ddot = 2. Exercises the z''' terms of theta_ddot.
TEST(Heading, AcceleratingCircleUsesThirdDerivative) {
  for (const double t : {0.4, 1.0, 1.7}) {
    const double ph = t * t, w = 2 * t, wd = 2.0;
    const double c = std::cos(ph), s = std::sin(ph);
    PathDerivatives<double> d;
    d.dz << -s * w, c * w;
    d.ddz << -c * w * w - s * wd, -s * w * w + c * wd;
    d.dddz << s * w * w * w - 3 * c * w * wd, -c * w * w * w - 3 * s * w * wd;
    const TangentHeading<double> h = tangent_heading(d);
    DOUBLES_EQUAL(0.0, skid::math::wrap_pi(h.theta_raw_rad - ph - skid::math::pi<double>() / 2), 1e-13);
    DOUBLES_EQUAL(w, h.dtheta_radps, 1e-13);
    DOUBLES_EQUAL(wd, h.ddtheta_radps2, 1e-12);
  }
}

TEST(Heading, TableUnwrapsNearestEntryAndClampsIndex) {
  HeadingTable<double, 4> table;
  table.push(3.0);
  table.push(6.5);
  table.push(10.0);
  LONGS_EQUAL(3, table.size());
  const double raw = skid::math::wrap_pi(6.4);  // 6.4 - 2 pi
  DOUBLES_EQUAL(6.4, table.unwrap(1, raw), 1e-12);
  DOUBLES_EQUAL(6.4 - 2 * skid::math::pi<double>(), table.unwrap(0, raw), 1e-12);
  DOUBLES_EQUAL(6.4 + 2 * skid::math::pi<double>(), table.unwrap(7, raw), 1e-12);  // clamped to entry 2
  DOUBLES_EQUAL(6.4 - 2 * skid::math::pi<double>(), table.unwrap(-3, raw), 1e-12);  // clamped to entry 0
}

// The nearest cell boundary: rounding half up inside the span, 0 before it and for NaN, the last at or beyond it.
TEST(Heading, NearestCellBoundaryRoundsInsideAndClampsOutside) {
  using skid::trajectory::nearest_cell_boundary;
  LONGS_EQUAL(0, nearest_cell_boundary(-2.5, 16));
  LONGS_EQUAL(0, nearest_cell_boundary(std::nan(""), 16));
  LONGS_EQUAL(0, nearest_cell_boundary(0.0, 16));
  LONGS_EQUAL(0, nearest_cell_boundary(0.49, 16));
  LONGS_EQUAL(1, nearest_cell_boundary(0.5, 16));
  LONGS_EQUAL(2, nearest_cell_boundary(2.4, 16));
  LONGS_EQUAL(16, nearest_cell_boundary(15.6, 16));
  LONGS_EQUAL(16, nearest_cell_boundary(16.0, 16));
  LONGS_EQUAL(16, nearest_cell_boundary(1e9, 16));
}
