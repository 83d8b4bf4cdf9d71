// Identical inputs must give bit-identical outputs.
#include <vector>

#include "conformance_scenario.hpp"
#include "conformance_util.hpp"

namespace imanav::filters {

using namespace conformance;

namespace {

struct Trace {
  std::vector<StateVector> x;
  std::vector<StateMatrix> P;
};

FilterStatus record(Filter& f, std::uint64_t seed, Trace& out) {
  const RangeBearingScenario scenario;
  constexpr int kRuns = 3, kSteps = 100;
  for (int run = 0; run < kRuns; ++run) {
    const FilterStatus s = scenario.run(f, seed + run, kSteps, [&](int, const StateVector&) {
      out.x.push_back(f.state());
      out.P.push_back(f.covariance());
    });
    if (!s.ok()) return s;
  }
  return FilterStatus::success();
}

long differences(const Trace& a, const Trace& b) {
  if (a.x.size() != b.x.size()) return static_cast<long>(std::max(a.x.size(), b.x.size()));
  long diff = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i)
    if (!bitEqual(a.x[i], b.x[i]) || !bitEqual(a.P[i], b.P[i])) ++diff;
  return diff;
}

}  // namespace

CheckResult checkDeterminism(const FilterFactory& make, std::uint64_t seed) {
  static constexpr const char* kName = "deterministic";
  return guarded(kName, [&] {
    auto first = build(make);
    auto second = build(make);
    Trace a, b, c;
    for (auto [f, t] : {std::pair{first.get(), &a}, {second.get(), &b}, {first.get(), &c}}) {
      const FilterStatus s = record(*f, seed, *t);
      if (!s.ok()) return result(kName, false, 1.0, 0.0, s.message());
    }
    const long fresh = differences(a, b), reused = differences(a, c);
    return result(kName, fresh == 0 && reused == 0, static_cast<double>(fresh + reused), 0.0,
                  format("%zu states compared; %ld differ between two instances, %ld after reset()",
                         a.x.size(), fresh, reused));
  });
}

}  // namespace imanav::filters
