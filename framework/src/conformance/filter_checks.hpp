#pragma once
// Filter plugins: built from validated parameters and run through the
// estimator conformance checks of imanav/filters/conformance.hpp.
#include <vector>

#include "imanav/conformance/check_line.hpp"
#include "imanav/conformance/options.hpp"
#include "imanav/filters/conformance.hpp"
#include "imanav/runtime/plugin.hpp"

namespace imanav::conformance::detail {

filters::ConformanceOptions filterOptions(const ConformanceOptions& o);

std::vector<CheckLine> filterChecks(const PluginDescriptor& d, const ParamSet& params, const ConformanceOptions& o);

}  // namespace imanav::conformance::detail
