#pragma once
// Sub-commands of the `imanav` command-line tool.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "imanav/runtime/plugin_registry.hpp"

namespace imanav::cli {

// Exit codes shared by all sub-commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // run-time failure, failed check
inline constexpr int kExitConfigError = 2; // invalid configuration or usage

// Each sub-command registers itself and sets `action` to what runs when it
// was chosen; the returned int is the process exit code.
using Action = std::function<int()>;

void addRunCommand(CLI::App& app, Action& action);
void addValidateCommand(CLI::App& app, Action& action);
void addPluginsCommand(CLI::App& app, Action& action);

// Loads the built-in plugins and IMANAV_PLUGIN_PATH; problems are printed as
// warnings (a broken third-party library does not stop the tool).
void loadDefaultPlugins(PluginRegistry& registry, bool quiet = false);

}  // namespace imanav::cli
