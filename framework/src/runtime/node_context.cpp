#include "imanav/runtime/node.hpp"

#include <filesystem>

#include "imanav/runtime/data_files.hpp"

#include "imanav/filters/filter.hpp"
#include "imanav/runtime/filter_factory.hpp"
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

std::string NodeContext::resolvePath(const std::string& param) const {
  const std::string& value = params.text(param);
  std::string resolved;
  if (value.rfind("builtin:", 0) == 0) {
    resolved = findConfigFile(value.substr(8));
    if (resolved.empty()) {
      throw ConfigError(params.where(param), "node '" + id + "': no shipped config file '" + value.substr(8) + "'",
                        "shipped files live under configs/; searched " + configSearchPathText());
    }
    return resolved;
  }
  std::filesystem::path p = value;
  if (p.is_relative() && !graph_dir.empty()) p = std::filesystem::path(graph_dir) / p;
  std::error_code ec;
  if (!std::filesystem::exists(p, ec)) {
    throw ConfigError(params.where(param), "node '" + id + "': parameter '" + param + "' names a missing path: " + p.string(),
                      "relative paths are taken from the graph file's directory; 'builtin:...' names a shipped config");
  }
  return p.lexically_normal().string();
}

int NodeContext::inputPort(const std::string& name) const {
  return findPort(ports, name, PortDirection::Input, id);
}

int NodeContext::inputConnections(const std::string& name) const {
  const int index = inputPort(name);
  if (!input_channels || index >= static_cast<int>(input_channels->size())) return 0;
  return (*input_channels)[static_cast<std::size_t>(index)];
}

int NodeContext::outputPort(const std::string& name) const {
  return findPort(ports, name, PortDirection::Output, id);
}

std::unique_ptr<filters::Filter> NodeContext::createFilter(const std::string& plugin,
                                                           const ConfigNodePtr& params,
                                                           const SourceLocation& where) const {
  return imanav::createFilter(registry, plugin, params, where, "node '" + id + "'");
}

}  // namespace imanav
