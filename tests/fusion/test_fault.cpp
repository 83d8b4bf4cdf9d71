// Faulty-IMU detection and isolation: a 0.5 deg/s gyro bias step on IMU 3 at
// t = 60 s must be detected, excluded from eq. (22) with a reason, and the
// solution must stay as good as without the fault.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "engines.hpp"
#include "imanav/fusion/fault_detector.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

namespace {

Scenario faultScenario(bool fault) {
  ScenarioOptions o;
  o.seed = 3;
  if (fault) {
    o.fault_imu = 3;
    o.fault_time = 60.0;
    o.fault_gyro_bias = {0.5 * std::numbers::pi / 180.0, 0.0, 0.0};
  }
  return makeScenario(o);
}

}  // namespace

TEST_CASE("fusion: a gyro bias step on IMU 3 is detected and excluded", "[fusion][fault]") {
  const Scenario clean = faultScenario(false);
  const Scenario faulty = faultScenario(true);
  for (Interpretation mode : {Interpretation::kClosedLoop, Interpretation::kFaithful}) {
    INFO("interpretation " << toString(mode));
    const ThreeLayerConfig cfg = mode == Interpretation::kClosedLoop ? closedLoopPreset(clean.array_noise)
                                                                     : faithfulPreset(clean.array_noise);
    const Errors ref = runThreeLayer(clean, cfg);
    ThreeLayerEngine engine(cfg);
    const Errors with_fault = runThreeLayer(faulty, engine);
    const ImuHealth& h = engine.health(3);
    WARN(toString(mode) << ": IMU 3 excluded at " << toSeconds(h.excluded_at) << " s, reason "
                        << toString(h.reason) << " (" << h.detail.data() << "); RMSE " << with_fault.vel_rmse
                        << " m/s / " << with_fault.hpos_rmse << " m vs fault-free " << ref.vel_rmse << " / "
                        << ref.hpos_rmse);
    CHECK_FALSE(h.included);
    CHECK((h.reason == ExclusionReason::kInnovationOutOfGate || h.reason == ExclusionReason::kRelativeErrorThreshold));
    CHECK(toSeconds(h.excluded_at) >= 60.0);
    CHECK(toSeconds(h.excluded_at) < 61.0);
    for (int i = 0; i < kImus; ++i)
      if (i != 3) CHECK(engine.health(i).included);
    CHECK(engine.layers().included_imus == kImus - 1);
    if (mode == Interpretation::kClosedLoop) {
      CHECK(with_fault.vel_rmse < 1.2 * ref.vel_rmse);
      CHECK(with_fault.hpos_rmse < 1.2 * ref.hpos_rmse);
      // Without isolation the fault corrupts the solution.
      ThreeLayerConfig off = cfg;
      off.fault.enabled = false;
      const Errors unprotected = runThreeLayer(faulty, off);
      WARN("closed loop without fault isolation: " << unprotected.vel_rmse << " m/s / " << unprotected.hpos_rmse
                                                   << " m, max attitude " << unprotected.max_att << " rad");
      CHECK(unprotected.max_att > 3.0 * with_fault.max_att);
    }
  }
}

TEST_CASE("fusion: a fault on the reference IMU excludes the reference", "[fusion][fault]") {
  ScenarioOptions o;
  o.seed = 4;
  o.fault_imu = 0;
  o.fault_time = 30.0;
  o.fault_gyro_bias = {0.0, 0.0, 0.5 * std::numbers::pi / 180.0};
  const Scenario s = makeScenario(o);
  ThreeLayerEngine engine(closedLoopPreset(s.array_noise));
  const Errors e = runThreeLayer(s, engine);
  WARN("reference fault: IMU 0 " << (engine.health(0).included ? "kept" : "excluded") << " at "
                                 << toSeconds(engine.health(0).excluded_at) << " s (" << engine.health(0).detail.data()
                                 << "); RMSE " << e.vel_rmse << " / " << e.hpos_rmse);
  CHECK_FALSE(engine.health(0).included);
  for (int i = 1; i < kImus; ++i) CHECK(engine.health(i).included);
  CHECK(e.hpos_rmse < 0.5 * gnssErrors(s).hpos_rmse);
}

TEST_CASE("fusion: an IMU readmitted after its producer was lost starts a NIS window of its own",
          "[fusion][fault]") {
  imanav::fusion::FaultConfig config;
  imanav::fusion::FaultDetector detector(3, config);
  std::vector<imanav::fusion::ImuHealth> health(3);
  imanav::fusion::Reason why{};
  // A full window of IMU 1 just inside the chi2(9 x 50) gate (about 590).
  for (int k = 0; k < config.nis_window; ++k) REQUIRE_FALSE(detector.nisWindowFailed(1, 11.0, health, why));
  // Its local filter starts again: the first innovations are larger. Over the
  // old window they would fail the new filter at its first update.
  imanav::fusion::FaultDetector kept = detector;
  CHECK(kept.nisWindowFailed(1, 60.0, health, why));
  // Readmitted, it is judged on a full window of its own updates only.
  detector.clearWindow(1);
  for (int k = 0; k + 1 < config.nis_window; ++k) CHECK_FALSE(detector.nisWindowFailed(1, 60.0, health, why));
  CHECK(detector.nisWindowFailed(1, 60.0, health, why));  // and still refused when they stay large
  // The other IMUs' windows are untouched.
  for (int k = 0; k < config.nis_window; ++k) CHECK_FALSE(detector.nisWindowFailed(2, 11.0, health, why));
  CHECK(detector.nisWindowFailed(2, 60.0, health, why));
}
