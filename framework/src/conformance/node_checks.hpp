#pragma once
// Behavioural checks of source, fusion and sink plugins from two recorded
// runs: declared ports match emissions, timestamps never go back, end of
// stream is handled, and the two runs are bit-identical.
#include <vector>

#include "imanav/conformance/check_line.hpp"
#include "imanav/conformance/options.hpp"
#include "node_run.hpp"

namespace imanav::conformance::detail {

std::vector<CheckLine> sourceChecks(const RunSetup& setup, const ConformanceOptions& o);
std::vector<CheckLine> nodeChecks(const RunSetup& setup, const ConformanceOptions& o);

// Lines from the two runs of one plugin (exposed for the two entry points).
std::vector<CheckLine> runChecks(const PluginDescriptor& d, const RunRecord& a, const RunRecord& b, bool is_source);

}  // namespace imanav::conformance::detail
