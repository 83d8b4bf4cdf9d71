// Monte-Carlo consistency of the GPS-aided single-IMU filter (9 states,
// closed loop): NEES of the true error against the filter covariance.
#include <catch2/catch.hpp>
#include <cmath>

#include "engines.hpp"
#include "imanav/base/gaussian.hpp"
#include "imanav/nav/earth.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

TEST_CASE("fusion: single-IMU GNSS/INS NEES is sane over 30 Monte-Carlo runs", "[fusion][nees]") {
  const int runs = 30;
  const double seconds = 60.0;
  double nees9 = 0.0, nees6 = 0.0;
  int samples = 0;
  for (int run = 0; run < runs; ++run) {
    ScenarioOptions o;
    o.seed = 500 + static_cast<std::uint64_t>(run);
    o.seconds = seconds;
    const Scenario s = makeScenario(o);
    SingleImuConfig cfg = singleConfig(s.single_noise);
    SingleImuEngine engine(cfg);
    // Initial error drawn from P(0).
    const GnssInsConfig& g = cfg.filter;
    GaussianRng rng(900 + static_cast<std::uint64_t>(run));
    const nav::NavState& t0 = s.truth->front().nav;
    Vector9d d;
    const double rm = nav::meridianRadius(t0.llh.x()) + t0.llh.z();
    const double rn = (nav::normalRadius(t0.llh.x()) + t0.llh.z()) * std::cos(t0.llh.x());
    for (int i = 0; i < 3; ++i) d(i) = g.initial_attitude_sigma(i) * rng();
    for (int i = 3; i < 6; ++i) d(i) = g.initial_velocity_sigma * rng();
    d(6) = g.initial_position_sigma.y() * rng() / rm;
    d(7) = g.initial_position_sigma.x() * rng() / rn;
    d(8) = g.initial_position_sigma.z() * rng();
    engine.initialize(correctNav(t0, -d));
    std::size_t gi = 0;
    for (std::size_t k = 0; k < s.truth->size(); ++k) {
      engine.addImu(s.single[k]);
      while (gi < s.gnss.size() && s.gnss[gi].t <= (*s.truth)[k].nav.t) {
        engine.addGnss(s.gnss[gi++]);
        if (toSeconds(s.gnss[gi - 1].t) < 10.0) continue;  // after the initial transient
        const Vector9d e = errorState(engine.solution(), (*s.truth)[k].nav);
        const Matrix9d P = engine.filter().covariance9();
        nees9 += e.dot(P.ldlt().solve(e));
        nees6 += e.tail<6>().dot(P.bottomRightCorner<6, 6>().ldlt().solve(e.tail<6>()));
        ++samples;
      }
    }
  }
  nees9 /= samples;
  nees6 /= samples;
  WARN("single-IMU NEES over " << runs << " runs x " << samples / runs << " fixes: 9-state " << nees9
                               << " (dim 9), velocity+position " << nees6 << " (dim 6)");
  // Sanity band fixed beforehand: the Gauss-Markov bias is folded into white
  // noise (no bias states), so an exact chi-square band does not apply; a
  // factor-2 band around the dimension catches a wrong Q/R scale or sign.
  CHECK(nees9 / 9.0 > 0.5);
  CHECK(nees9 / 9.0 < 2.0);
  CHECK(nees6 / 6.0 > 0.5);
  CHECK(nees6 / 6.0 < 2.0);
}
