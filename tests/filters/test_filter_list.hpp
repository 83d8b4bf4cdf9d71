#pragma once
// Every filter configuration under test, by name.
#include <memory>
#include <string>
#include <vector>

#include "imanav/filters/ckf.hpp"
#include "imanav/filters/conformance.hpp"
#include "imanav/filters/ekf.hpp"
#include "imanav/filters/srukf.hpp"
#include "imanav/filters/ukf.hpp"

namespace filters_test {

struct NamedFilter {
  std::string name;
  imanav::filters::FilterFactory make;
};

inline std::vector<NamedFilter> allFilters() {
  using namespace imanav::filters;
  return {
      {"ukf", [] { return std::make_unique<Ukf>(); }},
      {"ukf(eq16 W(m))",
       [] {
         UkfParams p;
         p.innovation_weights = InnovationWeights::Mean;
         return std::make_unique<Ukf>(p);
       }},
      {"ekf", [] { return std::make_unique<Ekf>(); }},
      {"ekf(numeric)",
       [] {
         EkfParams p;
         p.numeric_jacobians = true;
         return std::make_unique<Ekf>(p);
       }},
      {"ckf", [] { return std::make_unique<Ckf>(); }},
      {"srukf", [] { return std::make_unique<SrUkf>(); }},
  };
}

}  // namespace filters_test
