// Layer 1 on its own: the local filter estimates the error of IMU s
// RELATIVE TO THE REFERENCE (eq. 7 observes only the difference).
#include <catch2/catch.hpp>

#include "engines.hpp"
#include "imanav/fusion/local_filter.hpp"
#include "imanav/nav/strapdown.hpp"
#include "scenario.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

TEST_CASE("fusion: local filter tracks nav_s minus nav_ref for every filter kind", "[fusion][layer1]") {
  const std::vector<nav::TruthSample>& tr = truth(120.0);
  for (const char* kind : {"ukf", "ekf", "ckf", "srukf"}) {
    INFO("filter " << kind);
    LocalFilterConfig cfg;
    cfg.noise = processNoiseFrom(memsNoise(), 1.0, 2.0);
    LocalFilter lf(1, cfg, filterFactory(kind)());
    nav::Strapdown ref, s;
    ref.initialize(tr[0].nav);
    Vector9d offset;
    offset << 1e-3, -2e-3, 3e-3, 0.1, -0.05, 0.02, 1e-7, -1e-7, 1.0;
    s.initialize(correctNav(tr[0].nav, -offset));  // IMU s starts with a known relative error
    REQUIRE(lf.reset(tr[0].nav.llh, errorState(s.state(), ref.state())).ok());
    double max_dev = 0.0;
    for (std::size_t k = 0; k < 3000; ++k) {
      nav::ImuMeasurement m;
      m.t = tr[k].nav.t;
      m.gyro = tr[k].w_ib_b;
      m.accel = tr[k].f_b;
      const nav::NavState prev = s.state();
      ref.update(m);
      if (s.update(m) != nav::StrapdownStatus::kUpdated) continue;
      REQUIRE(lf.predict(errorContext(prev, m), errorContext(s.state(), m), 0.01).ok());
      const LocalUpdate u = lf.update(s.state(), ref.state());
      REQUIRE(u.status.ok());
      const Vector9d truth_rel = errorState(s.state(), ref.state());
      const Vector9d dev = metricError(lf.estimate() - truth_rel, ref.state().llh);
      max_dev = std::max(max_dev, dev.cwiseAbs().maxCoeff());
    }
    // After the first update the estimate follows the relative error to the
    // measurement-noise level (R: 1e-6 rad, 1e-5 m/s, 1e-4 m).
    CHECK(max_dev < 1e-3);
    const Vector9d final_rel = metricError(errorState(s.state(), ref.state()), ref.state().llh);
    CHECK(final_rel.norm() > 0.1);  // the two solutions really differ
    CHECK(metricError(lf.estimate(), ref.state().llh)(3) == Approx(final_rel(3)).epsilon(1e-3));
  }
}
