// Layer-3 GNSS gating: a 50 m position jump in the fixes is rejected by the
// chi-square innovation test, with the decision and its reason exposed.
#include <catch2/catch.hpp>
#include <cstring>

#include "engines.hpp"

using namespace fusion_test;
using namespace imanav;
using namespace imanav::fusion;

TEST_CASE("fusion: GNSS position jumps are gated with a reason", "[fusion][gate]") {
  ScenarioOptions o;
  o.seed = 5;
  o.gnss.jumps.push_back({60'000'000'000LL, Eigen::Vector3d(50.0, 0.0, 0.0), 5'000'000'000LL});
  const Scenario s = makeScenario(o);
  ThreeLayerEngine engine(closedLoopConfig(s.array_noise));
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
