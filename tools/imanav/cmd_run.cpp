#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"
#include "imanav/runtime/logging.hpp"

namespace imanav::cli {

namespace {

void onSignal(int) { requestStop(); }

struct RunArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  std::string log_level;
  std::string executor;
};

int runGraph(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.executor.empty()) sets.push_back("executor.type=" + a.executor);
  const GraphSpec spec = loadGraphSpec(a.file, sets);
  if (!a.log_level.empty()) logging::parseLevel(a.log_level);
  std::string out_dir;
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    out_dir = std::filesystem::absolute(a.out).string();
    logging::configure(a.log_level.empty() ? spec.logging.level : a.log_level, out_dir + "/log.txt");
    std::ofstream(out_dir + "/graph.resolved.yaml") << spec.root->toYaml();
  } else {
    logging::configure(a.log_level.empty() ? spec.logging.level : a.log_level);
  }
  PluginRegistry registry;
  loadDefaultPlugins(registry);
  auto graph = Graph::build(spec, registry, BuildOptions{out_dir, a.log_level});
  auto log = logging::get("imanav", a.log_level);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  RunOptions options;
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto wall0 = std::chrono::steady_clock::now();
  Timestamp first = -1;
  if (tty) {
    options.progress = [&](Timestamp t) {
      if (first < 0) first = t;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      const double sim = toSeconds(t - first);
      std::fprintf(stderr, "\r[imanav] %.1f s simulated, %.1fx real time   ", sim, wall > 0 ? sim / wall : 0.0);
      std::fflush(stderr);
    };
  }
  auto executor = makeExecutor(spec.executor);
  const RunStats stats = executor->run(*graph, options);
  if (tty) std::fprintf(stderr, "\n");
  const double sim = toSeconds(stats.last_time - stats.first_time);
  log->info("{}: {} messages delivered, {:.3f} s of data in {:.3f} s wall ({:.1f}x real time){}{}", spec.name,
            stats.delivered, sim, stats.wall_seconds, stats.wall_seconds > 0 ? sim / stats.wall_seconds : 0.0,
            stats.dropped ? ", " + std::to_string(stats.dropped) + " dropped (real-time overflow)" : std::string(),
            stats.interrupted ? ", interrupted" : "");
  return stats.interrupted ? 130 : kExitOk;
}

}  // namespace

namespace {
void addRunCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "Run a pipeline");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("graph", a->file, "Pipeline YAML file")->required();
  cmd->add_option("--out", a->out, "Directory for the run's outputs (created)");
  cmd->add_option("--set", a->sets, "Override a value: dotted.path=value (repeatable)");
  cmd->add_option("--log-level", a->log_level, "trace, debug, info, warn, error, critical or off");
  cmd->add_option("--executor", a->executor, "deterministic (default) or threaded");
  cmd->callback([&action, a] { action = [a] { return runGraph(*a); }; });
}

}  // namespace

const CommandRegistration kRegistration{"run", addRunCommand};

}  // namespace imanav::cli
