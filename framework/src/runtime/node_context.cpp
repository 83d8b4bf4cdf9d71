#include "imanav/runtime/node.hpp"

#include "imanav/filters/filter.hpp"
#include "imanav/runtime/plugin_registry.hpp"

namespace imanav {

namespace {
int findPort(const PortList* ports, const std::string& name, PortDirection dir, const std::string& id) {
  if (ports) {
    int index = 0;
    for (const auto& p : *ports) {
      if (p.direction == dir) {
        if (p.name == name) return index;
        ++index;
      }
    }
  }
  throw std::out_of_range("node '" + id + "' has no " +
                          (dir == PortDirection::Input ? "input" : "output") + " port '" + name + "'");
}
}  // namespace

int NodeContext::inputPort(const std::string& name) const {
  return findPort(ports, name, PortDirection::Input, id);
}

int NodeContext::outputPort(const std::string& name) const {
  return findPort(ports, name, PortDirection::Output, id);
}

std::unique_ptr<filters::Filter> NodeContext::createFilter(const std::string& plugin,
                                                           const ConfigNodePtr& params,
                                                           const SourceLocation& where) const {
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
    throw ConfigError(where, "node '" + id + "': unknown filter plugin '" + plugin + "'",
                      (near.empty() ? "" : "did you mean '" + near + "'? ") + "filter plugins: " + list);
  }
  IssueList issues;
  ParamSet validated = validateParams(d->params, params, where, "filter '" + plugin + "' of node '" + id + "'", issues);
  issues.throwIfAny();
  return d->create_filter(validated);
}

}  // namespace imanav
