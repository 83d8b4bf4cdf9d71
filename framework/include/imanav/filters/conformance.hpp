#pragma once
// Conformance checks that any Filter implementation (e.g. a plugin) must
// pass. Each check builds fresh filters from the factory, runs a fixed,
// seeded scenario and reports what it measured against its threshold.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "imanav/filters/filter.hpp"

namespace imanav::filters {

struct CheckResult {
  std::string name;
  bool pass = false;
  double measured = 0.0;
  double threshold = 0.0;
  std::string detail;
};

using FilterFactory = std::function<std::unique_ptr<Filter>()>;

// Linear-Gaussian 4-state constant velocity with 2-D position measurements:
// max |difference| of state and covariance (after every predict and update)
// to a textbook Kalman filter must be <= tolerance.
struct LinearCheckOptions {
  int steps = 200;
  double dt = 0.5;
  double tolerance = 1e-9;
  std::uint64_t seed = 11;
};
CheckResult checkLinearGaussian(const FilterFactory& make, const LinearCheckOptions& o = {});

// Weakly observable model (position + bias measured only as their sum, with
// a measurement 1e5 times more precise than the prior): every step must
// succeed and leave P symmetric positive definite. measured = failed steps.
struct StabilityCheckOptions {
  long steps = 100000;
  std::uint64_t seed = 12;
};
CheckResult checkCovarianceStability(const FilterFactory& make,
                                     const StabilityCheckOptions& o = {});

// Monte-Carlo consistency on 2-D range-bearing tracking of a constant-velocity
// target: NEES (dim 4) and NIS (dim 2) averaged over time steps 1..steps and
// `runs` runs per step must lie in the two-sided chi-square band of probability
// `confidence` with runs*steps*dim degrees of freedom. Each (step, run) sample
// comes from its own independent run, so that band is exact for a consistent
// filter (false-alarm rate 1 - confidence per check).
struct ConsistencyOptions {
  int runs = 50;
  int steps = 100;
  double confidence = 0.95;
  std::uint64_t seed = 13;
};
// {NEES, NIS} from one Monte-Carlo simulation.
std::vector<CheckResult> checkConsistency(const FilterFactory& make,
                                          const ConsistencyOptions& o = {});
CheckResult checkNees(const FilterFactory& make, const ConsistencyOptions& o = {});
CheckResult checkNis(const FilterFactory& make, const ConsistencyOptions& o = {});

// NaN/Inf inputs, non-positive-definite R/Q/P0, dimension mismatches, bad dt,
// models returning NaN: each must return its StatusCode and leave state and
// covariance bit-identical. measured = failed cases.
CheckResult checkBadInputs(const FilterFactory& make);

// Two fresh filters, and one filter reused after reset(), on identical inputs
// must give bit-identical states and covariances. measured = differing steps.
CheckResult checkDeterminism(const FilterFactory& make, std::uint64_t seed = 14);

struct ConformanceOptions {
  LinearCheckOptions linear;
  StabilityCheckOptions stability;
  ConsistencyOptions consistency;
  std::uint64_t determinism_seed = 14;
};
// All checks above, in that order.
std::vector<CheckResult> runConformance(const FilterFactory& make,
                                        const ConformanceOptions& o = {});

}  // namespace imanav::filters
