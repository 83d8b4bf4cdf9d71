// Layer-3 GNSS gating: a 50 m position jump in the fixes is rejected by the
// chi-square innovation test, with the decision and its reason exposed.
#include <catch2/catch.hpp>
#include <cstring>

#include "engines.hpp"
#include "imanav/nav/earth.hpp"
#include <cmath>

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

TEST_CASE("fusion: GNSS position jumps are gated with a reason", "[fusion][gate]") {
  ScenarioOptions o;
  o.seed = 5;
  o.gnss.jumps.push_back({60'000'000'000LL, Eigen::Vector3d(50.0, 0.0, 0.0), 5'000'000'000LL});
  const Scenario s = makeScenario(o);
  ThreeLayerEngine engine(closedLoopPreset(s.array_noise));
  engine.initialize(s.truth->front().nav);
  std::size_t gi = 0;
  int gated_in_jump = 0, accepted_in_jump = 0, gated_outside = 0;
  for (std::size_t k = 0; k < s.truth->size(); ++k) {
    engine.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), kImus));
    while (gi < s.gnss.size() && s.gnss[gi].t <= (*s.truth)[k].nav.t) {
      const GnssDecision d = engine.addGnss(s.gnss[gi]);
      const double t = toSeconds(s.gnss[gi++].t);
      const bool in_jump = t >= 60.0 && t < 65.0;
      if (d.verdict == GnssVerdict::kGated) {
        (in_jump ? gated_in_jump : gated_outside)++;
        CHECK(d.nis > d.threshold);
        CHECK(d.dim == 6);
        CHECK(std::strstr(d.reason.data(), "NIS") != nullptr);
      } else if (in_jump && d.verdict == GnssVerdict::kAccepted) {
        ++accepted_in_jump;
      }
    }
  }
  CHECK(gated_in_jump == 5);
  CHECK(accepted_in_jump == 0);
  CHECK(gated_outside <= 1);
  CHECK(engine.gnssRejected() == gated_in_jump + gated_outside);
}

TEST_CASE("fusion: after gate_reset_after gated fixes the gate re-opens and the filter follows the fixes",
          "[fusion][gate]") {
  // A lasting 50 m shift of the fixes (like the drift found after a GNSS
  // outage): 5 fixes are gated, the 6th re-opens the gate, the rest are used.
  ScenarioOptions o;
  o.seed = 5;
  o.gnss.jumps.push_back({60'000'000'000LL, Eigen::Vector3d(50.0, 0.0, 0.0), 60'000'000'000LL});
  const Scenario s = makeScenario(o);
  for (const int reset_after : {5, 0}) {
    INFO("gate_reset_after " << reset_after);
    ThreeLayerConfig c = closedLoopPreset(s.array_noise);
    c.joint.gate_reset_after = reset_after;
    ThreeLayerEngine engine(c);
    engine.initialize(s.truth->front().nav);
    std::size_t gi = 0;
    int gated = 0, recovered = 0, accepted_after = 0;
    double east_error_end = 0;
    for (std::size_t k = 0; k < s.truth->size(); ++k) {
      engine.addImu(std::span<const nav::ImuMeasurement>(s.array[k].data(), kImus));
      while (gi < s.gnss.size() && s.gnss[gi].t <= (*s.truth)[k].nav.t) {
        const GnssDecision d = engine.addGnss(s.gnss[gi]);
        const double t = toSeconds(s.gnss[gi++].t);
        if (t < 60.0 || t >= 120.0) continue;
        if (d.verdict == GnssVerdict::kGated) ++gated;
        if (d.recovered) {
          ++recovered;
          CHECK(d.verdict == GnssVerdict::kAccepted);
          CHECK(std::strstr(d.reason.data(), "accepted after 5 gated fixes") != nullptr);
        } else if (d.verdict == GnssVerdict::kAccepted) {
          ++accepted_after;
        }
      }
      if (toSeconds((*s.truth)[k].nav.t) <= 119.0)
        east_error_end = fusion::errorState(engine.solution(), (*s.truth)[k].nav)(7) *
                         (nav::normalRadius((*s.truth)[k].nav.llh.x()) + (*s.truth)[k].nav.llh.z()) *
                         std::cos((*s.truth)[k].nav.llh.x());
    }
    if (reset_after == 5) {
      CHECK(gated == 5);
      CHECK(recovered == 1);
      CHECK(accepted_after >= 50);
      CHECK(east_error_end == Approx(50.0).margin(5.0));  // follows the shifted fixes
    } else {
      CHECK(recovered == 0);
      CHECK(gated >= 55);  // never re-opened: the solution coasts on the IMA
      CHECK(std::abs(east_error_end) < 25.0);  // drifting (about 10 m in 60 s), not following the 50 m shift
    }
  }
}
