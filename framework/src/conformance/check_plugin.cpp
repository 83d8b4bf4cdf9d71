#include "imanav/conformance/conformance.hpp"

#include <filesystem>

#include "filter_checks.hpp"
#include "imanav/conformance/descriptor_checks.hpp"
#include "node_checks.hpp"
#include "param_checks.hpp"

namespace imanav::conformance {

namespace {

CheckLine descriptorLine(const PluginDescriptor& d) {
  const auto issues = descriptorIssues(d);
  CheckLine l;
  l.plugin = d.name;
  l.check = "descriptor_valid";
  l.pass = issues.empty();
  l.measured = static_cast<double>(issues.size());
  l.measure = "issues";
  l.bound = "= 0";
  for (const auto& i : issues) l.detail += (l.detail.empty() ? "" : "; ") + i;
  if (issues.empty()) {
    l.detail = std::string(pluginKindName(d.kind)) + " " + d.version + ", " + std::to_string(d.params.specs().size()) +
               " parameters, " + std::to_string(d.ports.size()) + " ports";
  }
  return l;
}

bool onlyMissingRequired(const IssueList& issues) {
  for (const auto& i : issues.issues()) {
    if (i.message.rfind("missing required parameter", 0) != 0) return false;
  }
  return true;
}

bool hasFactory(const PluginDescriptor& d) {
  return d.kind == PluginKind::Filter ? static_cast<bool>(d.create_filter) : static_cast<bool>(d.create_node);
}

}  // namespace

std::vector<CheckLine> checkPlugin(const PluginDescriptor& d, const PluginRegistry* registry,
                                   const ConformanceOptions& o) {
  std::vector<CheckLine> out{descriptorLine(d)};
  const ConfigNodePtr given = o.params && o.params->isMap() ? o.params->get(d.name) : nullptr;
  for (auto& l : detail::paramSchemaChecks(d, given)) out.push_back(std::move(l));

  const SourceLocation where{std::make_shared<const std::string>("<conformance of " + d.name + ">"), 0, 0};
  IssueList issues;
  ParamSet params = validateParams(d.params, given, where, "plugin '" + d.name + "'", issues);
  if (!issues.empty()) {
    CheckLine l;
    l.plugin = d.name;
    if (!given && onlyMissingRequired(issues)) {
      l.check = "needs_params";
      l.skipped = true;
      l.pass = !o.strict;
      l.detail = "skipped: needs params (give --params FILE):";
    } else {
      l.check = "params_given_valid";
      l.detail = "the params given for it do not validate:";
    }
    for (const auto& i : issues.issues()) l.detail += " " + i.message + ";";
    out.push_back(std::move(l));
    return out;
  }
  if (!hasFactory(d)) return out;

  std::vector<CheckLine> behaviour;
  if (d.kind == PluginKind::Filter) {
    behaviour = detail::filterChecks(d, params, o);
  } else if (d.kind != PluginKind::Tool) {
    detail::RunSetup setup;
    setup.plugin = &d;
    setup.params = std::move(params);
    setup.registry = registry;
    setup.graph_dir = o.params_dir.empty() ? std::filesystem::current_path().string() : o.params_dir;
    setup.where = where;
    behaviour = d.kind == PluginKind::Source ? detail::sourceChecks(setup, o) : detail::nodeChecks(setup, o);
  }
  for (auto& l : behaviour) out.push_back(std::move(l));
  return out;
}

std::vector<CheckLine> checkPluginLibrary(const std::string& path, const ConformanceOptions& o) {
  PluginRegistry registry;
  CheckLine loads;
  loads.plugin = std::filesystem::path(path).filename().string();
  loads.check = "loads";
  const PluginDescriptor* d = nullptr;
  try {
    d = &registry.loadLibrary(path);
  } catch (const std::exception& e) {
    loads.detail = e.what();
    return {loads};
  }
  if (o.load_default_plugins) {
    for (const auto& dir : PluginRegistry::defaultSearchPaths()) {
      std::vector<std::string> ignored;
      registry.loadDirectory(dir, ignored);
    }
  }
  loads.plugin = d->name;
  loads.pass = true;
  loads.detail = registry.plugin(d->name)->path + " (ABI " + std::to_string(kAbiVersion) + ")";
  std::vector<CheckLine> out{loads};
  for (auto& l : checkPlugin(*d, &registry, o)) out.push_back(std::move(l));
  return out;
}

}  // namespace imanav::conformance
