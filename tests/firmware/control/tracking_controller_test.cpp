// The controller interface's output record: nothing in it is left uninitialised.
#include <cmath>

#include "control/tracking_controller.hpp"

#include <CppUTest/TestHarness.h>

using skid::control::ControlOutput;
using skid::control::ControlStatus;

TEST_GROUP(ControlOutput){};

TEST(ControlOutput, DefaultIsZeroForceStatusOkAndNanDiagnostics) {
  const ControlOutput<double> d;
  CHECK_EQUAL(0.0, d.u[0]);
  CHECK_EQUAL(0.0, d.u[1]);
  CHECK(d.status == ControlStatus::kOk);
  for (int i = 0; i < 3; ++i) CHECK(std::isnan(d.e[i]));
  CHECK(std::isnan(d.y[0]) && std::isnan(d.y[1]));
  CHECK(std::isnan(d.eta) && std::isnan(d.det_kg));
  const ControlOutput<float> f;
  CHECK_EQUAL(0.0f, f.u[1]);
  CHECK(std::isnan(f.e[2]) && std::isnan(f.y[1]) && std::isnan(f.eta) && std::isnan(f.det_kg));
}
