// `imanav conformance PLUGIN_OR_LIBRARY...`: the plugin conformance kit.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "imanav/conformance/conformance.hpp"

namespace imanav::cli {

namespace {

struct ConformanceArgs {
  std::vector<std::string> targets;
  std::string params_file;
  std::uint64_t seed = 0;
  bool quick = false;
  bool strict = false;
};

bool looksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || std::filesystem::path(s).extension() == ".so";
}

// Library paths of the targets; a name that is no loaded plugin is a usage error.
bool resolveTargets(const std::vector<std::string>& targets, std::vector<std::string>& paths) {
  PluginRegistry registry;
  bool loaded = false;
  for (const auto& t : targets) {
    if (looksLikePath(t)) {
      paths.push_back(t);
      continue;
    }
    if (!loaded) loadDefaultPlugins(registry, true), loaded = true;
    if (const LoadedPlugin* p = registry.plugin(t)) {
      paths.push_back(p->path);
      continue;
    }
    std::string list;
    for (const auto& n : registry.names()) list += (list.empty() ? "" : ", ") + n;
    const std::string near = closestMatch(t, registry.names());
    std::cerr << "imanav conformance: '" << t << "' is neither a plugin library path nor a loaded plugin"
              << (near.empty() ? "" : "; did you mean '" + near + "'?") << "\n  plugins: " << list << "\n";
    return false;
  }
  return true;
}

int runConformanceCommand(const ConformanceArgs& a, bool seed_given) {
  conformance::ConformanceOptions o;
  if (!a.params_file.empty()) conformance::loadParamsFile(a.params_file, o);
  if (seed_given) o.seed = a.seed;
  o.quick = a.quick;
  o.strict = a.strict;
  std::vector<std::string> paths;
  if (!resolveTargets(a.targets, paths)) return kExitConfigError;
  std::vector<conformance::CheckLine> all;
  for (const auto& path : paths) {
    for (auto& line : conformance::checkPluginLibrary(path, o)) {
      std::cout << conformance::formatLine(line) << std::endl;
      all.push_back(std::move(line));
    }
  }
  const conformance::Tally t = conformance::tally(all);
  std::cout << conformance::formatTally(t) << "\n";
  return t.failed == 0 ? kExitOk : kExitFailure;
}

void addConformanceCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("conformance",
                                 "Check plugins against the plugin contract (docs/conformance.md); "
                                 "one line per check, exit 1 on any failure");
  auto args = std::make_shared<ConformanceArgs>();
  cmd->add_option("plugins", args->targets, "Plugin library paths (*.so) or names of loaded plugins")->required();
  cmd->add_option("--params", args->params_file, "YAML map: plugin name -> params, for plugins that need some")
      ->check(CLI::ExistingFile);
  auto* seed = cmd->add_option("--seed", args->seed, "Seed N of the filter checks (uses N..N+3)");
  cmd->add_flag("--quick", args->quick, "Shorter runs (1e4 stability steps, smaller Monte-Carlo, 5 s of data)");
  cmd->add_flag("--strict", args->strict, "Plugins that need params nobody gave fail instead of being skipped");
  cmd->callback([&action, args, seed] {
    action = [args, seed] { return runConformanceCommand(*args, seed->count() > 0); };
  });
}

}  // namespace

const CommandRegistration kRegistration{"conformance", addConformanceCommand};

}  // namespace imanav::cli
