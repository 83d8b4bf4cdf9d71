#include <iostream>

#include "commands.hpp"
#include "imanav/runtime/graph.hpp"

namespace imanav::cli {

namespace {
void addValidateCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("validate", "Check a pipeline file without running it");
  auto file = std::make_shared<std::string>();
  auto sets = std::make_shared<std::vector<std::string>>();
  cmd->add_option("graph", *file, "Pipeline YAML file")->required();
  cmd->add_option("--set", *sets, "Override a value: dotted.path=value (repeatable)");
  cmd->callback([&action, file, sets] {
    action = [file, sets] {
      const GraphSpec spec = loadGraphSpec(*file, *sets);
      PluginRegistry registry;
      loadDefaultPlugins(registry);
      const auto graph = Graph::build(spec, registry, BuildOptions{{}, "warn"});
      std::size_t inputs = 0;
      for (const auto& n : graph->nodes()) {
        for (int c : n.input_channels) inputs += static_cast<std::size_t>(c);
      }
      std::cout << *file << ": ok: graph '" << spec.name << "', " << graph->nodes().size() << " nodes, "
                << spec.connections.size() << " connections, executor " << spec.executor.type << "\n";
      return kExitOk;
    };
  });
}

}  // namespace

const CommandRegistration kRegistration{"validate", addValidateCommand};

}  // namespace imanav::cli
