#pragma once
// The plugin conformance kit: loads a plugin library and checks that its
// descriptor is valid, its parameter schema is honoured and it behaves:
// filters against the estimator checks of imanav/filters/conformance.hpp,
// sources and nodes by running them on their declared ports. See
// docs/conformance.md.
#include <string>
#include <vector>

#include "imanav/conformance/check_line.hpp"
#include "imanav/conformance/options.hpp"
#include "imanav/runtime/plugin_registry.hpp"

namespace imanav::conformance {

// Loads the library at `path` in a registry of its own and checks its plugin.
// A library that cannot be loaded or is not an imanav plugin gives a single
// failing "loads" line.
std::vector<CheckLine> checkPluginLibrary(const std::string& path, const ConformanceOptions& o = {});

// Checks an already loaded plugin. `registry` (may be null) is what its nodes
// see as NodeContext::registry, e.g. to create filters.
std::vector<CheckLine> checkPlugin(const PluginDescriptor& d, const PluginRegistry* registry,
                                   const ConformanceOptions& o = {});

}  // namespace imanav::conformance
