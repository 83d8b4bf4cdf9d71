// Error-free data (Table 1 errors exactly calibrated, no noise, exact GNSS
// fixes): every engine must reproduce the truth. The filters keep their MEMS
// tuning, so this also checks that no layer injects errors of its own.
#include <catch2/catch.hpp>

#include "engines.hpp"

using namespace fusion_test;
using namespace imanav::fusion;

namespace {

const Scenario& errorFree() {
  static const Scenario s = [] {
    ScenarioOptions o;
    o.noise = false;
    o.seconds = 120.0;
    return makeScenario(o);
  }();
  return s;
}

void requireTight(const char* name, const Errors& e) {
  INFO(name << ": velocity RMSE " << e.vel_rmse << " m/s, horizontal RMSE " << e.hpos_rmse << " m, max "
            << e.max_hpos << " m, max attitude " << e.max_att << " rad");
  // Mechanization alone reproduces the truth to ~1e-5 m (tests/nav); a layer
  // mixing up a sign or a unit shows up as metres.
  CHECK(e.vel_rmse < 1e-3);
  CHECK(e.max_hpos < 1e-2);
  CHECK(e.max_att < 1e-4);
}

}  // namespace

TEST_CASE("fusion: error-free data, every engine tracks the truth", "[fusion][error_free]") {
  const Scenario& s = errorFree();
  requireTight("closed loop", runThreeLayer(s, closedLoopPreset(s.array_noise)));
  requireTight("faithful", runThreeLayer(s, faithfulPreset(s.array_noise)));
  requireTight("single IMU", runSingle(s));
  requireTight("virtual IMU", runVirtual(s));
}

TEST_CASE("fusion: error-free data, no IMU is excluded and every fix is accepted", "[fusion][error_free]") {
  const Scenario& s = errorFree();
  ThreeLayerEngine e(closedLoopPreset(s.array_noise));
  runThreeLayer(s, e);
  CHECK(e.layers().included_imus == kImus);
  CHECK(e.gnssRejected() == 0);
  CHECK(e.gnssAccepted() == static_cast<int>(s.gnss.size()));
}
