// The estimators are interchangeable in every layer.
#include <catch2/catch.hpp>

#include "engines.hpp"

using namespace fusion_test;
using namespace imanav::fusion;

TEST_CASE("fusion: closed-loop engine with ukf, ekf, ckf and srukf", "[fusion][filters]") {
  ScenarioOptions o;
  o.seed = 2;
  o.seconds = 60.0;
  const Scenario s = makeScenario(o);
  const Errors gps = gnssErrors(s);
  Errors ukf;
  for (FilterKind kind : {FilterKind::kUkf, FilterKind::kEkf, FilterKind::kCkf, FilterKind::kSrUkf}) {
    ThreeLayerConfig c = closedLoopConfig(s.array_noise);
    c.local_filter = factoryFor(kind);
    c.joint_filter = factoryFor(kind);
    ThreeLayerEngine engine(c);
    const Errors e = runThreeLayer(s, engine);
    WARN(toString(kind) << ": " << e.vel_rmse << " m/s / " << e.hpos_rmse << " m, " << e.us_per_epoch
                        << " us/epoch");
    if (kind == FilterKind::kUkf) ukf = e;
    CHECK(e.hpos_rmse < 0.5 * gps.hpos_rmse);
    CHECK(engine.layers().included_imus == kImus);
    // The error models are nearly linear: every filter gives the same answer.
    CHECK(e.vel_rmse == Approx(ukf.vel_rmse).epsilon(0.05));
    CHECK(e.hpos_rmse == Approx(ukf.hpos_rmse).epsilon(0.05));
  }
}
