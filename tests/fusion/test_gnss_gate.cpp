// GNSS gating (gnss_gate.hpp): a 50 m position jump in the fixes is rejected
// by layer 3's chi-square innovation test, with the decision and its reason
// exposed; a lasting shift re-opens the gate; the gate's rules and its
// covariance raise on their own.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cstring>

#include "engines.hpp"
#include "imanav/base/gaussian.hpp"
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

TEST_CASE("fusion: after reopen_after gated fixes the gate re-opens and the filter follows the fixes",
          "[fusion][gate]") {
  // A lasting 50 m shift of the fixes (like the drift found after a GNSS
  // outage): 5 fixes are gated, the 6th re-opens the gate, the rest are used.
  ScenarioOptions o;
  o.seed = 5;
  o.gnss.jumps.push_back({60'000'000'000LL, Eigen::Vector3d(50.0, 0.0, 0.0), 60'000'000'000LL});
  const Scenario s = makeScenario(o);
  for (const int reset_after : {5, 0}) {
    INFO("reopen_after " << reset_after);
    ThreeLayerConfig c = closedLoopPreset(s.array_noise);
    c.joint.gate.reopen_after = reset_after;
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

namespace {

// A 9-state covariance with correlations between attitude, velocity and
// position (as prediction builds them), H and R of eq. (26) with velocity.
struct GateProblem {
  filters::StateMatrix P;
  filters::MeasJacobian H;
  filters::MeasMatrix R;
  filters::MeasVector nu;
};

GateProblem gateProblem(std::uint64_t seed) {
  GaussianRng rng(seed);
  GateProblem g;
  Eigen::Matrix<double, 9, 9> a;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) a(i, j) = rng();
  const Eigen::Matrix<double, 9, 1> sd =
      (Eigen::Matrix<double, 9, 1>() << 1e-3, 1e-3, 5e-3, 0.05, 0.05, 0.05, 1e-7, 1e-7, 0.5).finished();
  const Eigen::Matrix<double, 9, 9> c = a * a.transpose() / 9.0 + Eigen::Matrix<double, 9, 9>::Identity();
  g.P = sd.asDiagonal() * c * sd.asDiagonal();
  const double rm = 6.4e6, rn = 4.2e6;
  g.H = filters::MeasJacobian::Zero(6, 9);
  for (int k = 0; k < 6; ++k) g.H(k, 3 + k) = k == 3 ? rm : k == 4 ? rn : 1.0;
  g.R = filters::MeasMatrix::Zero(6, 6);
  g.R.diagonal() << 0.01, 0.01, 0.04, 0.04, 0.04, 0.16;
  g.nu = filters::MeasVector(6);
  for (int k = 0; k < 6; ++k) g.nu(k) = (5.0 + 10.0 * std::abs(rng())) * std::sqrt(g.R(k, k) + 0.3);
  return g;
}

double nisOf(const GateProblem& g, const filters::StateMatrix& P) {
  const filters::MeasMatrix S = g.H * P * g.H.transpose() + g.R;
  return g.nu.dot(S.llt().solve(g.nu));
}

bool symmetricPositiveDefinite(const filters::StateMatrix& P) {
  return (P - P.transpose()).cwiseAbs().maxCoeff() <= 1e-14 * P.cwiseAbs().maxCoeff() &&
         Eigen::LLT<filters::StateMatrix>(P).info() == Eigen::Success;
}

}  // namespace

TEST_CASE("fusion: a gate re-opening scales the whole covariance: attitude and velocity too, SPD, NIS = m",
          "[fusion][gate]") {
  const GnssGate gate(GnssGateConfig{});
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    INFO("seed " << seed);
    const GateProblem g = gateProblem(seed);
    REQUIRE(nisOf(g, g.P) > gate.threshold(6));
    filters::StateMatrix P1;
    double scale = 0.0;
    REQUIRE(gate.inflate(g.P, g.H, g.nu, g.R, P1, scale));
    CHECK(scale > 1.0);
    CHECK(nisOf(g, P1) == Approx(6.0).epsilon(1e-8));  // the expected NIS of a consistent filter
    CHECK(nisOf(g, P1) < gate.threshold(6));
    CHECK(symmetricPositiveDefinite(P1));
    for (int i = 0; i < 9; ++i) CHECK(P1(i, i) == Approx(scale * g.P(i, i)).epsilon(1e-12));  // attitude rows 0-2 too
    // Correlations kept: the correlation matrix is unchanged.
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 9; ++j)
        CHECK(P1(i, j) / std::sqrt(P1(i, i) * P1(j, j)) ==
              Approx(g.P(i, j) / std::sqrt(g.P(i, i) * g.P(j, j))).margin(1e-12));
  }
}

TEST_CASE("fusion: the measured-states raise of the paper preset leaves attitude untouched and decorrelated",
          "[fusion][gate]") {
  GnssGateConfig c;
  c.inflation = GateInflation::kMeasuredStates;
  const GnssGate gate(c);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const GateProblem g = gateProblem(seed);
    filters::StateMatrix P1;
    double scale = 0.0;
    REQUIRE(gate.inflate(g.P, g.H, g.nu, g.R, P1, scale));
    CHECK(scale == 1.0);
    CHECK(symmetricPositiveDefinite(P1));
    for (int i = 0; i < 3; ++i) CHECK(P1(i, i) == g.P(i, i));
    int raised = 0;
    for (int i = 3; i < 9; ++i) {
      if (P1(i, i) > g.P(i, i)) {
        ++raised;
        for (int j = 0; j < 9; ++j)
          if (j != i) CHECK(P1(i, j) == 0.0);
      }
    }
    CHECK(raised > 0);
  }
}

TEST_CASE("fusion: the gate rejects only once armed and re-opens after reopen_after gated fixes", "[fusion][gate]") {
  GnssGateConfig c;
  c.arm_after = 3;
  c.reopen_after = 2;
  GnssGate gate(c);
  gate.restart();
  const double big = 10.0 * gate.threshold(3), small = 0.5 * gate.threshold(3);
  // Not armed: a fix above the gate is used (P raised), one inside it too.
  CHECK(gate.check(big, 3) == GateAction::kBeforeArmed);
  gate.accepted(GateAction::kBeforeArmed);
  CHECK(gate.check(small, 3) == GateAction::kPass);
  gate.accepted(GateAction::kPass);
  CHECK_FALSE(gate.armed());
  gate.accepted(gate.check(big, 3));
  CHECK(gate.armed());
  // Armed: gated twice, the third re-opens and disarms the gate again.
  CHECK(gate.check(big, 3) == GateAction::kReject);
  gate.gated(5, big, 3);
  CHECK(gate.check(big, 3) == GateAction::kReject);
  gate.gated(6, big, 3);
  CHECK(gate.check(big, 3) == GateAction::kReopen);
  gate.accepted(GateAction::kReopen);
  CHECK_FALSE(gate.armed());
  CHECK(gate.check(big, 3) == GateAction::kBeforeArmed);
  CHECK(gate.check(INFINITY, 3) == GateAction::kReject);
  const GnssGateStats& s = gate.stats();
  CHECK(s.accepted == 4);
  CHECK(s.gated == 2);
  CHECK(s.reopened == 1);
  CHECK(s.before_armed == 2);
  CHECK(s.first_gated_t == 5);
  CHECK(s.first_gated_nis == big);
  CHECK(s.first_gated_threshold == gate.threshold(3));
  gate.restart();
  CHECK(gate.stats().accepted == 0);
  CHECK_FALSE(gate.armed());
  // arm_after 0: armed from the start (the paper preset).
  c.arm_after = 0;
  CHECK(GnssGate(c).check(big, 3) == GateAction::kReject);
}

TEST_CASE("fusion: before it is armed the gate still refuses an outlier beyond unarmed_limit gates", "[fusion][gate]") {
  GnssGateConfig c;
  c.arm_after = 20;
  c.reopen_after = 3;
  c.unarmed_limit = 1000.0;
  GnssGate gate(c);
  gate.restart();
  const double gate3 = gate.threshold(3);
  CHECK(gate.check(999.0 * gate3, 3) == GateAction::kBeforeArmed);
  // A fix 1.1 km off a few-cm filter (NIS ~1e9): an outlier, armed or not.
  const double outlier = 1e9;
  CHECK(gate.check(outlier, 3) == GateAction::kReject);
  gate.gated(1, outlier, 3);
  CHECK(gate.check(outlier, 3) == GateAction::kReject);
  gate.gated(2, outlier, 3);
  CHECK(gate.check(outlier, 3) == GateAction::kReject);
  gate.gated(3, outlier, 3);
  // Three in a row: the filter, not the fixes, is what is off; re-open.
  CHECK(gate.check(outlier, 3) == GateAction::kReopen);
  CHECK_FALSE(gate.armed());
  c.unarmed_limit = 0.5;
  CHECK_THROWS_WITH(GnssGate(c), Catch::Contains("unarmed_limit must be >= 1"));
}
