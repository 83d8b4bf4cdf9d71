#pragma once
// Probes of a plugin's parameter schema through validateParams: an unknown
// key, the defaults, values just outside each range, an unknown choice.
#include <vector>

#include "imanav/conformance/check_line.hpp"
#include "imanav/runtime/plugin.hpp"

namespace imanav::conformance::detail {

// `given` (may be null) is the plugin's map from the params file; probes are
// laid over it so that required parameters stay satisfied.
std::vector<CheckLine> paramSchemaChecks(const PluginDescriptor& d, const ConfigNodePtr& given);

}  // namespace imanav::conformance::detail
