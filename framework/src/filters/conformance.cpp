#include "imanav/filters/conformance.hpp"

namespace imanav::filters {

std::vector<CheckResult> runConformance(const FilterFactory& make, const ConformanceOptions& o) {
  std::vector<CheckResult> out{checkLinearGaussian(make, o.linear),
                               checkCovarianceStability(make, o.stability)};
  for (CheckResult& r : checkConsistency(make, o.consistency)) out.push_back(std::move(r));
  out.push_back(checkBadInputs(make));
  out.push_back(checkDeterminism(make, o.determinism_seed));
  return out;
}

}  // namespace imanav::filters
