#include "imanav/conformance/options.hpp"

#include <filesystem>

namespace imanav::conformance {

void loadParamsFile(const std::string& path, ConformanceOptions& o) {
  const ConfigNodePtr root = ConfigNode::loadFile(path);
  if (!root->isMap() && !root->isNull()) {
    throw ConfigError(root->location(), "conformance params file must be a map keyed by plugin name",
                      "write `plugin_name: {param: value, ...}`");
  }
  IssueList issues;
  if (root->isMap()) {
    for (const auto& e : root->entries()) {
      if (!e.value->isMap() && !e.value->isNull()) {
        issues.add(e.value->location(), "params of plugin '" + e.key + "' must be a map, got a " + e.value->kindName(),
                   "write `" + e.key + ": {param: value, ...}`");
      }
    }
  }
  issues.throwIfAny();
  o.params = root;
  o.params_dir = std::filesystem::absolute(path).parent_path().string();
}

}  // namespace imanav::conformance
