// Node SDK solution guard (nodes/solution_guard.hpp): the last check before
// a fused solution leaves its node or is written.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "imanav/nodes/solution_guard.hpp"

using namespace imanav;

namespace {

NavSolution plausible() {
  NavSolution s;
  s.header.t = fromSeconds(12.34);
  s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  s.vel_enu = Eigen::Vector3d(250.0, -9'000.0, 30.0);  // a fast aircraft, within 1e4 m/s per axis
  s.llh = Eigen::Vector3d(1.5, -3.0, 20'000.0);
  s.covariance.setIdentity();
  return s;
}

}  // namespace

TEST_CASE("solution guard: plausible solutions pass, diverged ones name node, time and value", "[solution_guard]") {
  CHECK(nodes::implausibility(plausible()).empty());
  CHECK_NOTHROW(nodes::requirePlausible(plausible(), "ins"));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* expect;
    void (*change)(NavSolution&, double);
  };
  const Case cases[] = {
      {"velocity north -1.2e+04 m/s beyond 1e+04 m/s", [](NavSolution& s, double) { s.vel_enu.y() = -1.2e4; }},
      {"velocity up nan m/s", [](NavSolution& s, double n) { s.vel_enu.z() = n; }},
      {"height -3e+87 m beyond", [](NavSolution& s, double) { s.llh.z() = -3e87; }},
      {"latitude 1.6 rad beyond", [](NavSolution& s, double) { s.llh.x() = 1.6; }},
      {"longitude inf rad", [](NavSolution& s, double) { s.llh.y() = HUGE_VAL; }},
      {"attitude quaternion not finite", [](NavSolution& s, double n) { s.q_nb.w() = n; }},
      {"attitude quaternion not finite or not a rotation", [](NavSolution& s, double) { s.q_nb.coeffs().setZero(); }},
      {"covariance not finite", [](NavSolution& s, double n) { s.covariance(4, 2) = n; }},
  };
  // What only the physical bounds refuse passes the finite check (a free
  // mechanization may drift that far); a NaN does not.
  NavSolution drifted = plausible();
  drifted.llh.z() = -3e6;
  drifted.vel_enu.x() = 2e4;
  CHECK(nodes::implausibility(drifted, nodes::SolutionCheck::kFinite).empty());
  CHECK_FALSE(nodes::implausibility(drifted).empty());
  drifted.llh.y() = NAN;
  CHECK_THROWS_WITH(nodes::requirePlausible(drifted, "raw", nodes::SolutionCheck::kFinite),
                    Catch::StartsWith("node `raw` diverged at 12.340 s: longitude nan rad"));
  for (const Case& c : cases) {
    NavSolution s = plausible();
    c.change(s, nan);
    INFO(c.expect);
    CHECK_THAT(nodes::implausibility(s), Catch::StartsWith(c.expect));
    try {
      nodes::requirePlausible(s, "ins");
      FAIL("not refused");
    } catch (const std::runtime_error& e) {
      CHECK_THAT(e.what(), Catch::StartsWith(std::string("node `ins` diverged at 12.340 s: ") + c.expect));
      CHECK_THAT(e.what(), Catch::Contains("the solutions before are written"));
    }
  }
}
