// Bit-exact message comparison used by the determinism checks.
#include <catch2/catch.hpp>

#include <cmath>

#include "imanav/conformance/message_equal.hpp"

using namespace imanav;
using conformance::sameMessage;

TEST_CASE("messages compare field by field, bit-exact") {
  NavSolution a;
  a.header = {5, 1};
  a.producer.assign("x");
  a.covariance(3, 4) = 0.25;
  NavSolution b = a;
  CHECK(sameMessage(a, b));
  b.covariance(3, 4) = std::nextafter(0.25, 1.0);
  CHECK_FALSE(sameMessage(a, b));
  b = a;
  b.producer.assign("y");
  CHECK_FALSE(sameMessage(a, b));
  b = a;
  b.header.seq = 2;
  CHECK_FALSE(sameMessage(a, b));
  b = a;
  b.q_nb.w() = -1;
  CHECK_FALSE(sameMessage(a, b));
}

TEST_CASE("NaN equals NaN, -0 differs from +0, types must match") {
  ImuSample a;
  a.specific_force[0] = std::nan("");
  CHECK(sameMessage(a, a));
  ImuSample b;
  b.angular_rate[2] = -0.0;
  CHECK_FALSE(sameMessage(ImuSample{}, b));
  GnssFix g;
  CHECK_FALSE(sameMessage(ImuSample{}, g));
  HealthStatus h1, h2;
  h2.text.assign("degraded");
  CHECK_FALSE(sameMessage(h1, h2));
  ErrorStateEstimate e1, e2;
  e2.valid = false;
  CHECK_FALSE(sameMessage(e1, e2));
}
