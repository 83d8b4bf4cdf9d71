#pragma once
// The one way the framework makes an estimator: a filter plugin by name,
// its parameters validated against the plugin's schema. Nodes reach it
// through NodeContext::createFilter (their `filter` parameter); tests and
// tools that drive the fusion library directly through filterFactory().
#include <functional>
#include <memory>
#include <string>

#include "imanav/filters/filter.hpp"
#include "imanav/base/config_node.hpp"

namespace imanav {

class PluginRegistry;

// The filter plugin `plugin` of `registry` (may be null: no plugins) with
// `params` (a YAML map, may be null: the plugin's defaults). `owner` names
// who asks in the messages (e.g. "node 'local_1'"). Throws ConfigError at
// `where` for an unknown plugin (with the closest name) or bad parameters.
std::unique_ptr<filters::Filter> createFilter(const PluginRegistry* registry, const std::string& plugin,
                                              const ConfigNodePtr& params, const SourceLocation& where,
                                              const std::string& owner);

// A factory that makes that filter on every call (fusion::FilterFactory).
std::function<std::unique_ptr<filters::Filter>()> filterFactory(const PluginRegistry& registry, const std::string& plugin,
                                                                const ConfigNodePtr& params = {});

}  // namespace imanav
