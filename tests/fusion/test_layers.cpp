// The layer classes on their own (local_layer.hpp, compensation_layer.hpp,
// joint_layer.hpp, pending_fix.hpp): the per-epoch logic that the layer node
// plugins and ThreeLayerEngine share.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "imanav/fusion/compensation_layer.hpp"
#include "imanav/fusion/joint_layer.hpp"
#include "imanav/fusion/local_layer.hpp"
#include "imanav/fusion/pending_fix.hpp"
#include "imanav/fusion/three_layer_config.hpp"
#include "imanav/nav/strapdown.hpp"
#include "engines.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

namespace {

nav::ImuMeasurement truthSample(const nav::TruthSample& s) {
  nav::ImuMeasurement m;
  m.t = s.nav.t;
  m.gyro = s.w_ib_b;
  m.accel = s.f_b;
  return m;
}

nav::GnssMeasurement fixAt(const nav::NavState& x, Timestamp t) {
  nav::GnssMeasurement g;
  g.t = t;
  g.llh = x.llh;
  g.vel_enu = x.vel_enu;
  g.pos_std_enu = Eigen::Vector3d::Constant(1.0);
  g.vel_std_enu = Eigen::Vector3d::Constant(0.1);
  return g;
}

}  // namespace

TEST_CASE("fusion: a pending fix is released at the first epoch at or after its time", "[fusion][layers]") {
  PendingFix p;
  CHECK(p.takeDue(fromSeconds(10.0)) == nullptr);
  nav::GnssMeasurement f;
  f.t = fromSeconds(1.005);
  p.hold(f);
  CHECK(p.held());
  CHECK(p.takeDue(fromSeconds(1.0)) == nullptr);
  const nav::GnssMeasurement* due = p.takeDue(fromSeconds(1.01));
  REQUIRE(due != nullptr);
  CHECK(due->t == f.t);
  CHECK_FALSE(p.held());
  CHECK(p.takeDue(fromSeconds(1.02)) == nullptr);
  // A newer fix replacing a held one is counted, not dropped silently.
  p.hold(f);
  f.t = fromSeconds(1.5);
  p.hold(f);
  CHECK(p.replaced() == 1);
  CHECK(p.takeDue(fromSeconds(2.0))->t == fromSeconds(1.5));
}

TEST_CASE("fusion: the local layer primes, steps over dt and follows a relative error", "[fusion][layers][layer1]") {
  const std::vector<nav::TruthSample>& tr = truth(60.0);
  LocalLayerConfig cfg;
  cfg.imu_noise = memsNoise();
  LocalLayer layer(1, cfg, filterFactory("ukf")());
  layer.initialize(tr[0].nav.llh);
  Vector9d offset;
  offset << 0.0, 0.0, 0.0, 0.05, -0.02, 0.01, 0.0, 0.0, 0.0;
  nav::Strapdown ref, s;
  ref.initialize(tr[0].nav);
  s.initialize(correctNav(tr[0].nav, -offset));  // IMU s moves 5 cm/s east of the reference
  int steps = 0;
  for (std::size_t k = 1; k < 1000; ++k) {
    const nav::ImuMeasurement m = truthSample(tr[k]);
    ref.update(m);
    s.update(m);
    const LocalStep st = layer.step(m, s.state(), ref.state());
    if (k == 1) {
      CHECK(st.primed_only);  // the first epoch only records the solution
      // Against a reference: X_s(0) = the measured difference (as after a switch).
      layer.restart(s.state(), ref.state().llh, errorState(s.state(), ref.state()));
      continue;
    }
    REQUIRE_FALSE(st.primed_only);
    REQUIRE(st.valid);
    CHECK(std::isfinite(st.nis));
    ++steps;
  }
  CHECK(steps == 998);
  const Vector9d rel = errorState(s.state(), ref.state());
  CHECK((layer.estimate() - rel).segment<3>(3).norm() < 1e-4);
  // Closed loop: both re-centred on one solution, the relative error restarts at 0.
  layer.recentre(ref.state());
  CHECK(layer.estimate().norm() == 0.0);
  layer.restart(s.state(), ref.state().llh, rel);
  CHECK((layer.estimate() - rel).norm() < 1e-12);
}

TEST_CASE("fusion: the compensation layer's decisions, eq. (21) at the fix epoch and reference switching",
          "[fusion][layers][layer2]") {
  const std::vector<nav::TruthSample>& tr = truth(10.0);
  CompensationLayerConfig cfg;
  cfg.imu_count = 4;
  cfg.fault.min_included = 2;
  CompensationLayer layer(cfg);
  const nav::NavState x = tr[100].nav;
  std::array<Vector9d, 4> rel{};
  for (int i = 0; i < 4; ++i) {
    rel[i].setZero();
    rel[i](3) = 0.1 * i;  // IMU i moves 0.1 i m/s east of the reference
    layer.setSolution(i, correctNav(x, -rel[i]));
  }
  for (int i = 1; i < 4; ++i) layer.setLocal(i, i != 2, rel[i], 9.0);  // IMU 2's local filter failed
  CHECK_FALSE(layer.assessLocalUpdates(x.t));
  CHECK(layer.checkArray(x.t) == -1);
  CHECK_FALSE(layer.health(2).included);
  CHECK(layer.health(2).reason == ExclusionReason::kFilterFailure);
  CHECK(layer.includedCount() == 3);
  // A fix held for a later epoch enters eq. (21) only at that epoch.
  layer.holdFix(fixAt(x, x.t + fromSeconds(0.005)));
  CHECK_FALSE(layer.fuseEpoch(x.t));
  // eq. (22), centroid: the mean of IMUs 0, 1, 3 (east velocity + 4/3 * 0.1).
  CHECK(layer.fused().vel_enu.x() - x.vel_enu.x() == Approx(0.4 / 3.0).margin(1e-12));
  CHECK(layer.fuseEpoch(x.t + fromSeconds(0.01)));
  CHECK(layer.compensation().rawOffset()(0) == Approx(0.4 / 3.0).margin(1e-12));
  // IMU 3 becomes the reference (the smallest NIS window); X_i against it.
  layer.setLocal(1, true, rel[1], 50.0);
  layer.setLocal(3, true, rel[3], 1.0);
  layer.assessLocalUpdates(x.t);
  CHECK(layer.switchReference() == 3);
  CHECK(layer.reference() == 3);
  CHECK(layer.estimate(3).norm() == 0.0);
  CHECK(layer.estimate(0)(3) == Approx(-0.3).margin(1e-9));
  CHECK(layer.estimate(1)(3) == Approx(-0.2).margin(1e-9));
  // A lost producer leaves the array whatever min_included says, and comes back.
  layer.markLost(0, x.t, "gone");
  layer.markLost(1, x.t, "gone");
  CHECK(layer.includedCount() == 1);
  layer.readmit(0);
  CHECK(layer.health(0).included);
  CHECK(layer.includedCount() == 2);
  layer.reset();
  CHECK(layer.reference() == 0);
  CHECK(layer.includedCount() == 4);
}

TEST_CASE("fusion: the joint layer uses a held fix at its epoch and re-centres in the closed loop",
          "[fusion][layers][layer3]") {
  const std::vector<nav::TruthSample>& tr = truth(10.0);
  for (const bool closed : {true, false}) {
    INFO((closed ? "closed loop" : "faithful"));
    const ThreeLayerConfig preset = closed ? closedLoopConfig(memsNoise(), 5) : faithfulConfig(memsNoise(), 5);
    JointLayer layer(preset.jointLayer(), filterFactory("ukf")());
    layer.initialize(tr[0].nav);
    int fixes = 0, recentres = 0;
    for (std::size_t k = 1; k < 600; ++k) {
      const nav::NavState& x = tr[k].nav;
      if (k % 100 == 50) layer.holdFix(fixAt(x, x.t - fromSeconds(0.004)));  // between epochs k-1 and k
      const JointStep st = layer.step(x, x, truthSample(tr[k]), 0.01);
      CHECK(st.solution.t == x.t);
      if (st.fix_used) {
        ++fixes;
        CHECK(k % 100 == 50);
        CHECK(st.decision.verdict == GnssVerdict::kAccepted);
      }
      if (st.recentre) {
        ++recentres;
        layer.recentred(st.solution);
        CHECK(layer.error().norm() == 0.0);
      }
    }
    CHECK(fixes == 6);
    CHECK(layer.accepted() == 6);
    CHECK(layer.rejected() == 0);
    // Closed loop: at every fix and at least every recentre_period (1 s) in between.
    if (closed) {
      CHECK(recentres >= 6);
      CHECK(recentres <= 12);
    } else {
      CHECK(recentres == 0);
    }
  }
}

TEST_CASE("fusion: the mean sample averages the IMUs in use only", "[fusion][layers][layer3]") {
  std::array<nav::ImuMeasurement, 3> s{};
  for (int i = 0; i < 3; ++i) {
    s[i].t = 7;
    s[i].imu_index = i;
    s[i].gyro = Eigen::Vector3d::Constant(i);
    s[i].accel = Eigen::Vector3d::Constant(10.0 * i);
  }
  const bool use[3] = {true, false, true};
  const nav::ImuMeasurement m = meanSample(s.data(), use, 3, 1);
  CHECK(m.gyro.x() == 1.0);
  CHECK(m.accel.z() == 10.0);
  CHECK(m.imu_index == 1);
  const bool none[3] = {false, false, false};
  CHECK(meanSample(s.data(), none, 3, 2).gyro.x() == 2.0);
}
