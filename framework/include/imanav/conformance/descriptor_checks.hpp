#pragma once
// Static checks of a plugin descriptor: names, version, factory, ports and
// parameter specs (default type and range, choices, docs).
#include <string>
#include <vector>

#include "imanav/runtime/plugin.hpp"

namespace imanav::conformance {

// True for a non-empty [a-z0-9_]+ identifier.
bool isIdentifier(const std::string& s);

// One human-readable problem per violation; empty when the descriptor is valid.
std::vector<std::string> descriptorIssues(const PluginDescriptor& d);
std::vector<std::string> paramSpecIssues(const ParamSpec& spec);

}  // namespace imanav::conformance
