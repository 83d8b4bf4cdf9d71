#include <iostream>

#include "commands.hpp"

namespace imanav::cli {

void loadDefaultPlugins(PluginRegistry& registry, bool quiet) {
  for (const auto& dir : PluginRegistry::defaultSearchPaths()) {
    std::vector<std::string> errors;
    registry.loadDirectory(dir, errors);
    if (!quiet) {
      for (const auto& e : errors) std::cerr << "imanav: warning: " << e << "\n";
    }
  }
}

}  // namespace imanav::cli
