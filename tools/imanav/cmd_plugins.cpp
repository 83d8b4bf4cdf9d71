#include <iostream>

#include "commands.hpp"
#include "imanav/runtime/plugin_docs.hpp"

namespace imanav::cli {

namespace {
void addPluginsCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("plugins", "List the loaded plugins with their ports and parameters");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Print Markdown (the source of docs/plugins.md)");
  cmd->callback([&action, markdown] {
    action = [markdown] {
      PluginRegistry registry;
      loadDefaultPlugins(registry);
      const auto all = registry.all();
      std::cout << (*markdown ? describePluginsMarkdown(all) : describePluginsText(all));
      return kExitOk;
    };
  });
}

}  // namespace

const CommandRegistration kRegistration{"plugins", addPluginsCommand};

}  // namespace imanav::cli
