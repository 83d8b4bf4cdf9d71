#include <iostream>
#include <map>

#include "commands.hpp"

namespace imanav::cli {

namespace {
std::map<std::string, CommandSetup>& commandTable() {
  static std::map<std::string, CommandSetup> table;
  return table;
}
}  // namespace

CommandRegistration::CommandRegistration(const char* name, CommandSetup setup) { commandTable()[name] = setup; }

void addRegisteredCommands(CLI::App& app, Action& action) {
  for (const auto& [name, setup] : commandTable()) setup(app, action);
}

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
