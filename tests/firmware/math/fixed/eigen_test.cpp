// Q31.32 as an Eigen scalar: the fixed-size operations the core uses, against the same operations in
// double (exact where the operands and results are representable, within rounding otherwise).
#include <cstdint>

#include <Eigen/Core>

#include "math/rotation.hpp"
#include "math/scalar_math.hpp"
#include "support.hpp"

#include <CppUTest/TestHarness.h>

using skid::test::Q;

TEST_GROUP(FixedEigen){};

TEST(FixedEigen, FixedSizeAlgebraMatchesDouble) {
  Eigen::Matrix3d a;
  a << 1.5, -2, 0.25, 3, 0.5, -1, 0, 2, 4;
  const Eigen::Vector3d v(0.5, -1.25, 2);
  const Eigen::Matrix<Q, 3, 3> aq = a.cast<Q>();
  const Eigen::Matrix<Q, 3, 1> vq = v.cast<Q>();
  // Products of dyadic numbers with few bits are exact.
  CHECK((aq * vq).cast<double>() == a * v);
  CHECK((aq.transpose() * aq).cast<double>() == a.transpose() * a);
  CHECK((aq * Q(2) - aq).cast<double>() == a);
  DOUBLES_EQUAL(v.squaredNorm(), static_cast<double>(vq.squaredNorm()), 0.0);
  DOUBLES_EQUAL(v.dot(a.col(1)), static_cast<double>(vq.dot(aq.col(1))), 0.0);
  CHECK(vq.allFinite());
  CHECK((Eigen::Matrix<Q, 2, 2>::Identity() * Q(3)).cast<double>() == Eigen::Matrix2d::Identity() * 3);
  Eigen::Matrix<Q, 2, 2> m;
  m << Q(1), Q(2), Q(3), Q(4);
  m /= Q(4);
  CHECK(m.cast<double>() == (Eigen::Matrix2d() << 0.25, 0.5, 0.75, 1).finished());
  CHECK(vq.cwiseAbs().cast<double>() == v.cwiseAbs());
  CHECK(vq.head<2>().cast<double>() == v.head<2>());
}

TEST(FixedEigen, RotationsAgreeWithDoubleToTheFunctionError) {
  for (double th = -7.0; th <= 7.0; th += 0.173) {
    const Eigen::Matrix3d r = skid::math::rotation_star(th);
    const Eigen::Matrix3d rq = skid::math::rotation_star(Q(th)).cast<double>();
    CHECK((r - rq).cwiseAbs().maxCoeff() <= 1.5 * std::ldexp(1.0, -32));
  }
  DOUBLES_EQUAL(skid::math::wrap_pi(10.0), static_cast<double>(skid::math::wrap_pi(Q(10.0))), 1e-9);
  DOUBLES_EQUAL(skid::math::wrap_pi(-10.0), static_cast<double>(skid::math::wrap_pi(Q(-10.0))), 1e-9);
}
