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

using CommandSetup = void (*)(CLI::App& app, Action& action);

// Each sub-command's file registers itself with a static CommandRegistration,
// so adding a command touches no other file:
//   static const CommandRegistration reg{"run", addRunCommand};
// Commands are added to the app in name order.
struct CommandRegistration {
  CommandRegistration(const char* name, CommandSetup setup);
};
void addRegisteredCommands(CLI::App& app, Action& action);

// Loads the built-in plugins and IMANAV_PLUGIN_PATH; problems are printed as
// warnings (a broken third-party library does not stop the tool).
void loadDefaultPlugins(PluginRegistry& registry, bool quiet = false);

}  // namespace imanav::cli
