// Monte-Carlo NEES / NIS consistency on the range-bearing benchmark.
#include <Eigen/Cholesky>
#include <limits>

#include "conformance_scenario.hpp"
#include "conformance_util.hpp"
#include "imanav/filters/chi_square.hpp"

namespace imanav::filters {

using namespace conformance;

namespace {

// e^T C^-1 e; +infinity if the sizes disagree or C is not positive definite.
template <class V, class M, class LLT>
double normalizedSquare(const V& e, const M& C, LLT& llt) {
  if (e.size() == 0 || C.rows() != e.size() || C.cols() != e.size())
    return std::numeric_limits<double>::infinity();
  llt.compute(C);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return e.dot(llt.solve(e));
}

struct Averages {
  double nees = 0.0;
  double nis = 0.0;
  FilterStatus status;
};

// Every NEES/NIS sample comes from its own independent run: for each time
// step k = 1..steps, `runs` fresh runs of exactly k steps contribute their
// final NEES and NIS. The runs*steps samples are then independent chi-square
// variables, so their sum is chi-square with runs*steps*dim degrees of freedom.
// (Averaging all steps of the same runs instead would correlate the samples
// through the slowly varying estimation error and make that band far too tight.)
Averages monteCarlo(const FilterFactory& make, const ConsistencyOptions& o) {
  const RangeBearingScenario scenario;
  Averages a;
  Eigen::LLT<StateMatrix> llt_p(kMaxState);
  Eigen::LLT<MeasMatrix> llt_s(kMaxMeas);
  double nees_sum = 0.0, nis_sum = 0.0;
  for (int k = 1; k <= o.steps; ++k) {
    for (int run = 0; run < o.runs; ++run) {
      auto f = build(make);
      const std::uint64_t seed = (o.seed * 1000003ULL + k) * 1000003ULL + run;
      a.status = scenario.run(*f, seed, k, [&](int step, const StateVector& truth) {
        if (step + 1 != k) return;
        nees_sum += normalizedSquare(truth - f->state(), f->covariance(), llt_p);
        nis_sum += normalizedSquare(f->lastInnovation(), f->lastInnovationCovariance(), llt_s);
      });
      if (!a.status.ok()) return a;
    }
  }
  const double samples = static_cast<double>(o.runs) * o.steps;
  a.nees = nees_sum / samples;
  a.nis = nis_sum / samples;
  return a;
}

CheckResult bandCheck(const char* name, double value, int dim, const ConsistencyOptions& o) {
  const double samples = static_cast<double>(o.runs) * o.steps;
  const double dof = samples * dim;
  const double lo = chiSquareQuantile(0.5 * (1.0 - o.confidence), dof) / samples;
  const double hi = chiSquareQuantile(0.5 * (1.0 + o.confidence), dof) / samples;
  const bool pass = value >= lo && value <= hi;
  return result(name, pass, value, hi,
                format("averaged over steps 1..%d, %d independent runs per step; expected %d, "
                       "%.0f%% band [%.4f, %.4f]",
                       o.steps, o.runs, dim, 100.0 * o.confidence, lo, hi));
}

}  // namespace

std::vector<CheckResult> checkConsistency(const FilterFactory& make, const ConsistencyOptions& o) {
  static constexpr const char* kNees = "monte_carlo_nees";
  static constexpr const char* kNis = "monte_carlo_nis";
  Averages a;
  const CheckResult guard = guarded(kNees, [&] {
    a = monteCarlo(make, o);
    return result(kNees, a.status.ok(), 0.0, 0.0, a.status.message());
  });
  if (!guard.pass) return {guard, result(kNis, false, 0.0, 0.0, guard.detail)};
  return {bandCheck(kNees, a.nees, 4, o), bandCheck(kNis, a.nis, 2, o)};
}

CheckResult checkNees(const FilterFactory& make, const ConsistencyOptions& o) {
  return checkConsistency(make, o)[0];
}

CheckResult checkNis(const FilterFactory& make, const ConsistencyOptions& o) {
  return checkConsistency(make, o)[1];
}

}  // namespace imanav::filters
