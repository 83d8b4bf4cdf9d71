#include "imanav/runtime/filter_factory.hpp"

#include <vector>

#include "imanav/base/config_error.hpp"
#include "imanav/runtime/params.hpp"
#include "imanav/runtime/plugin_registry.hpp"

namespace imanav {

std::unique_ptr<filters::Filter> createFilter(const PluginRegistry* registry, const std::string& plugin,
                                              const ConfigNodePtr& params, const SourceLocation& where,
                                              const std::string& owner) {
  const PluginDescriptor* d = registry ? registry->find(plugin) : nullptr;
  if (!d || d->kind != PluginKind::Filter) {
    std::vector<std::string> filters;
    if (registry) {
      for (const auto* p : registry->all()) {
        if (p->kind == PluginKind::Filter) filters.push_back(p->name);
      }
    }
    std::string list;
    for (const auto& f : filters) list += (list.empty() ? "" : ", ") + f;
    const std::string near = closestMatch(plugin, filters);
    throw ConfigError(where, owner + ": unknown filter plugin '" + plugin + "'",
                      (near.empty() ? "" : "did you mean '" + near + "'? ") + "filter plugins: " + list);
  }
  IssueList issues;
  ParamSet validated = validateParams(d->params, params, where, "filter '" + plugin + "' of " + owner, issues);
  issues.throwIfAny();
  return d->create_filter(validated);
}

std::function<std::unique_ptr<filters::Filter>()> filterFactory(const PluginRegistry& registry, const std::string& plugin,
                                                                const ConfigNodePtr& params) {
  return [&registry, plugin, params] { return createFilter(&registry, plugin, params, SourceLocation{}, "filterFactory"); };
}

}  // namespace imanav
