// Table 1 errors (calibrated: only the MEMS stochastic errors remain) over
// 120 s of the paper flight, seeds 1-5 fixed beforehand. Compares the
// three-layer engine (closed-loop interpretation and faithful reading) with
// GPS alone, the paper's GPS-aided single IMU (white-noise variance 1/5 of an
// array IMU, sec. III.B.2), one array IMU with the same filter, and the
// sensor-level virtual IMU.
#include <catch2/catch.hpp>

#include "engines.hpp"

using namespace fusion_test;
using namespace imanav::fusion;

TEST_CASE("fusion: GPS-aided IMA vs GPS, single IMU and virtual IMU over 5 seeds", "[fusion][accuracy]") {
  double ratio_single_v = 0.0, ratio_single_p = 0.0, ratio_imu0_v = 0.0, ratio_imu0_p = 0.0;
  const int seeds = 5;
  for (int seed = 1; seed <= seeds; ++seed) {
    ScenarioOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    const Scenario s = makeScenario(o);
    const Errors gps = gnssErrors(s);
    const Errors single = runSingle(s);
    const Errors imu0 = runArrayImu(s, 0);
    const Errors virt = runVirtual(s);
    ThreeLayerEngine closed_engine(closedLoopPreset(s.array_noise));
    const Errors closed = runThreeLayer(s, closed_engine);
    const Errors faithful = runThreeLayer(s, faithfulPreset(s.array_noise));
    WARN("seed " << seed << " RMSE velocity [m/s] / horizontal position [m]:"
                 << "\n  GPS alone           " << gps.vel_rmse << " / " << gps.hpos_rmse
                 << "\n  single IMU (1/5 var) " << single.vel_rmse << " / " << single.hpos_rmse << "  ("
                 << single.us_per_epoch << " us/epoch)"
                 << "\n  array IMU0 alone    " << imu0.vel_rmse << " / " << imu0.hpos_rmse
                 << "\n  virtual IMU         " << virt.vel_rmse << " / " << virt.hpos_rmse << "  ("
                 << virt.us_per_epoch << " us/epoch)"
                 << "\n  IMA closed loop     " << closed.vel_rmse << " / " << closed.hpos_rmse << "  ("
                 << closed.us_per_epoch << " us/epoch)"
                 << "\n  IMA faithful        " << faithful.vel_rmse << " / " << faithful.hpos_rmse << "  ("
                 << faithful.us_per_epoch << " us/epoch)");
    // GPS-aided IMA beats GPS alone by far.
    CHECK(closed.vel_rmse < 0.5 * gps.vel_rmse);
    CHECK(closed.hpos_rmse < 0.5 * gps.hpos_rmse);
    // Closed loop with re-centring at every fix is the virtual IMU at the
    // navigation level (same mean sensor data, same filter).
    CHECK(closed.vel_rmse == Approx(virt.vel_rmse).epsilon(0.01));
    CHECK(closed.hpos_rmse == Approx(virt.hpos_rmse).epsilon(0.01));
    // The working interpretation beats the literal one.
    CHECK(closed.vel_rmse < faithful.vel_rmse);
    CHECK(closed.hpos_rmse < faithful.hpos_rmse);
    // No false exclusion, no fix gated on fault-free data.
    CHECK(closed_engine.layers().included_imus == kImus);
    CHECK(closed_engine.gnssRejected() <= 1);
    ratio_single_v += closed.vel_rmse / single.vel_rmse / seeds;
    ratio_single_p += closed.hpos_rmse / single.hpos_rmse / seeds;
    ratio_imu0_v += closed.vel_rmse / imu0.vel_rmse / seeds;
    ratio_imu0_p += closed.hpos_rmse / imu0.hpos_rmse / seeds;
  }
  WARN("mean RMSE ratio IMA/single (1/5 var): velocity " << ratio_single_v << ", position " << ratio_single_p
                                                          << "; IMA/array IMU0: velocity " << ratio_imu0_v
                                                          << ", position " << ratio_imu0_p);
  // Measured finding (docs/fusion.md): with 1 Hz GNSS (2.5 m, 0.1 m/s) the
  // GNSS noise dominates; the IMA is on par with the paper's single IMU and
  // better in velocity than one IMU of the array. Asserted: not worse than
  // the single IMU by more than 15% on average, better than IMU0 in velocity.
  CHECK(ratio_single_v < 1.15);
  CHECK(ratio_single_p < 1.15);
  CHECK(ratio_imu0_v < 1.0);
}

TEST_CASE("fusion: full 600 s paper flight, closed-loop IMA vs single IMU", "[fusion][accuracy][long]") {
  ScenarioOptions o;
  o.seed = 11;
  o.seconds = 600.0;
  const Scenario s = makeScenario(o);
  const Errors gps = gnssErrors(s);
  const Errors single = runSingle(s);
  const Errors closed = runThreeLayer(s, closedLoopPreset(s.array_noise));
  const Errors faithful = runThreeLayer(s, faithfulPreset(s.array_noise));
  WARN("600 s seed 11 RMSE velocity / horizontal: GPS " << gps.vel_rmse << " / " << gps.hpos_rmse << ", single "
                                                         << single.vel_rmse << " / " << single.hpos_rmse
                                                         << ", IMA closed " << closed.vel_rmse << " / "
                                                         << closed.hpos_rmse << " (" << closed.us_per_epoch
                                                         << " us/epoch), IMA faithful " << faithful.vel_rmse
                                                         << " / " << faithful.hpos_rmse);
  CHECK(closed.vel_rmse < 0.5 * gps.vel_rmse);
  CHECK(closed.hpos_rmse < 0.5 * gps.hpos_rmse);
  CHECK(closed.max_att < 0.02);  // attitude stays observable over the manoeuvres
}
