#pragma once
// Human-readable plugin listings generated from the descriptors: the
// `imanav plugins` text and the docs/plugins.md Markdown.
#include <string>
#include <vector>

#include "imanav/runtime/plugin.hpp"

namespace imanav {

std::string describePluginsText(const std::vector<const PluginDescriptor*>& plugins);
std::string describePluginsMarkdown(const std::vector<const PluginDescriptor*>& plugins);

}  // namespace imanav
