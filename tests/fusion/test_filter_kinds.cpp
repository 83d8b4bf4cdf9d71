// The estimators are interchangeable in every layer.
#include <catch2/catch.hpp>

#include <string>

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
  for (const char* kind : {"ukf", "ekf", "ckf", "srukf"}) {
    ThreeLayerEngine engine(closedLoopPreset(s.array_noise, kind));
    const Errors e = runThreeLayer(s, engine);
    WARN(kind << ": " << e.vel_rmse << " m/s / " << e.hpos_rmse << " m, " << e.us_per_epoch
                        << " us/epoch");
    if (std::string(kind) == "ukf") ukf = e;
    CHECK(e.hpos_rmse < 0.5 * gps.hpos_rmse);
    CHECK(engine.layers().included_imus == kImus);
    // The error models are nearly linear: every filter gives the same answer.
    CHECK(e.vel_rmse == Approx(ukf.vel_rmse).epsilon(0.05));
    CHECK(e.hpos_rmse == Approx(ukf.hpos_rmse).epsilon(0.05));
  }
}
