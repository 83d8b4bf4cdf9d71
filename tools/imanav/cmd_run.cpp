#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "run_plots.hpp"
#include "imanav/base/atomic_file.hpp"
#include "imanav/deploy/dds_transport.hpp"
#include "imanav/runtime/deployment.hpp"
#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"
#include "imanav/runtime/logging.hpp"
#include "imanav/runtime/run_summary.hpp"
#include "imanav/runtime/seed_sweep.hpp"
#include "seed_workers.hpp"

namespace imanav::cli {

namespace {

void onSignal(int) { requestStop(); }

struct RunArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  std::string log_level;
  std::string executor;
  std::string process;  // --process: run only this part of a split graph, over DDS
  int runs = 1;
  std::string seeds;  // --seeds A-B: a shard of a sweep
  int jobs = 1;       // --jobs J: seeds in J processes at once
  bool print_table = true;
  bool plots = false;  // --plots: RUN_DIR/plots/*.png after the run
};

// --process NAME must be one of the graph's processes (node `process:` keys, "main" by default).
void checkProcess(const GraphSpec& spec, const std::string& name) {
  std::set<std::string> names;
  for (const auto& n : spec.nodes) names.insert(processOf(n));
  if (names.count(name)) return;
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError(spec.root->location(), "graph '" + spec.name + "' has no process '" + name + "'",
                    "its processes: " + known + " (set with `process:` on nodes)");
}

int runGraph(const RunArgs& a) {
  std::vector<std::string> sets = a.sets;
  if (!a.executor.empty()) sets.push_back("executor.type=" + a.executor);
  const GraphSpec spec = loadGraphSpec(a.file, sets);
  if (!a.log_level.empty()) logging::parseLevel(a.log_level);
  const bool split = !a.process.empty();
  if (split) checkProcess(spec, a.process);
  std::string out_dir;
  if (!a.out.empty()) {
    std::filesystem::create_directories(a.out);
    out_dir = std::filesystem::absolute(a.out).string();
    const std::string suffix = split && a.process != "main" ? "-" + a.process : "";
    logging::configure(a.log_level.empty() ? spec.logging.level : a.log_level, out_dir + "/log" + suffix + ".txt");
    std::ofstream(out_dir + "/graph.resolved" + suffix + ".yaml") << spec.root->toYaml();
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
  std::unique_ptr<deploy::DdsTransport> transport;
  std::unique_ptr<Executor> executor;
  if (split) {
    // Only this process's nodes, on the threaded executor (watermarks keep
    // the lockstep across processes); links to the others over DDS.
    transport = std::make_unique<deploy::DdsTransport>(deploy::DdsTransportOptions{a.process, "", 30.0});
    Deployment deployment{a.process, transport.get()};
    executor = makeExecutor(spec.executor, deployment);
    log->info("process '{}' of graph '{}' over DDS (domain config {})", a.process, spec.name,
              std::getenv("IMANAV_DDS_CONFIG") ? std::getenv("IMANAV_DDS_CONFIG") : "configs/dds/loopback.xml");
  } else {
    executor = makeExecutor(spec.executor);
  }
  const RunStats stats = executor->run(*graph, options);
  if (tty) std::fprintf(stderr, "\n");
  const double sim = toSeconds(stats.last_time - stats.first_time);
  log->info("{}: {} messages delivered, {:.3f} s of data in {:.3f} s wall ({:.1f}x real time){}{}", spec.name,
            stats.delivered, sim, stats.wall_seconds, stats.wall_seconds > 0 ? sim / stats.wall_seconds : 0.0,
            stats.dropped ? ", " + std::to_string(stats.dropped) + " dropped (real-time overflow)" : std::string(),
            stats.interrupted ? ", interrupted" : "");
  if (stats.remote_gaps || stats.remote_lost || stats.remote_refused) {
    log->warn("links to other processes: {} samples missing, {} producers lost, {} samples refused", stats.remote_gaps,
              stats.remote_lost, stats.remote_refused);
  }
  if (!out_dir.empty() && a.print_table) {
    const auto summary = std::filesystem::path(out_dir) / "summary.json";
    if (std::filesystem::exists(summary)) std::cout << formatTable2(readRunSummary(summary.string()));
  }
  if (a.plots && !stats.interrupted) {
    // The run's outputs are complete; missing plots only warn.
    const PlotOutcome plots = writePlots(out_dir);
    if (!plots.ok) log->warn("plots not written: {}", plots.problem);
  }
  return stats.interrupted ? 130 : kExitOk;
}

// The arguments of `imanav run` for seed k alone, into DIR/run_K.
RunArgs seedArgs(const RunArgs& a, int k) {
  RunArgs one = a;
  one.runs = 1;
  one.seeds.clear();
  one.jobs = 1;
  one.print_table = false;
  one.out = (std::filesystem::path(a.out) / seedRunFolder(k)).string();
  one.sets.push_back("vars.seed=" + std::to_string(k));
  return one;
}

// The same run as a command line of this executable, for a worker process.
SeedCommand seedCommand(const RunArgs& a, int k) {
  const RunArgs one = seedArgs(a, k);
  SeedCommand c{k, {"run", one.file, "--out", one.out, "--no-table"}, one.out};
  for (const auto& s : one.sets) c.args.insert(c.args.end(), {"--set", s});
  if (!one.log_level.empty()) c.args.insert(c.args.end(), {"--log-level", one.log_level});
  if (!one.executor.empty()) c.args.insert(c.args.end(), {"--executor", one.executor});
  if (one.plots) c.args.push_back("--plots");
  return c;
}

// --runs N (seeds 1..N) or --seeds A-B: the graph once per seed K with
// vars.seed = K, into DIR/run_K, one after another or in --jobs processes;
// then the mean of every value with a `_std` twin, read back in seed order,
// into DIR/summary.json (--runs) or DIR/summary-A-B.json (--seeds).
int runSeeds(const RunArgs& a) {
  const bool shard = !a.seeds.empty();
  const std::string flag = shard ? "--seeds " + a.seeds : "--runs " + std::to_string(a.runs);
  if (a.out.empty()) throw std::invalid_argument(flag + " needs --out DIR");
  if (!a.process.empty()) throw std::invalid_argument(flag + " cannot be combined with --process (run seeds of a whole graph)");
  const SeedRange range = shard ? parseSeedRange(a.seeds) : SeedRange{1, a.runs};
  const GraphSpec probe = loadGraphSpec(a.file, a.sets);
  if (!probe.vars.count("seed")) {
    throw ConfigError(probe.root->location(), flag + " needs a `seed` variable in the graph",
                      "declare `vars: {seed: 1}` and use ${seed} for every random seed");
  }
  std::vector<std::string> config_sets = a.sets;
  if (!a.executor.empty()) config_sets.push_back("executor.type=" + a.executor);
  const std::string config_hash = sweepConfigHash(a.file, config_sets);
  if (a.jobs > 1 && range.count() > 1) {
    std::vector<SeedCommand> commands;
    for (int k = range.first; k <= range.last; ++k) commands.push_back(seedCommand(a, k));
    const int rc = runSeedCommands(commands, a.jobs);
    if (rc != kExitOk) return rc;
  } else {
    for (int k = range.first; k <= range.last; ++k) {
      const RunArgs one = seedArgs(a, k);
      try {
        const int rc = runGraph(one);
        if (rc != kExitOk) return rc;
      } catch (...) {
        std::cerr << "imanav: seed " << k << " failed (its folder: " << one.out << "):\n";
        throw;
      }
    }
  }
  const RunSummary mean = aggregateSeeds(a.out, range, config_hash);
  writeFileAtomically(std::filesystem::path(a.out) / sweepSummaryName(range, shard), runSummaryJson(mean));
  std::cout << "mean over " << range.count() << " seeds (" << formatSeedRange(range) << "):\n" << formatTable2(mean);
  return kExitOk;
}

}  // namespace

namespace {
void addRunCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("run", "Run a pipeline");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("graph", a->file, "Pipeline YAML file")->required();
  auto* out = cmd->add_option("--out", a->out, "Directory for the run's outputs (created)");
  cmd->add_option("--set", a->sets, "Override a value: dotted.path=value (repeatable)");
  cmd->add_option("--log-level", a->log_level, "trace, debug, info, warn, error, critical or off");
  cmd->add_option("--executor", a->executor, "deterministic (default) or threaded");
  cmd->add_option("--process", a->process,
                  "Run only the nodes of this process of a split graph; links to the others over DDS (imanav launch)");
  cmd->add_flag("--plots", a->plots,
               "Then draw the run's plots into OUT/plots (as `imanav plot`; needs Python 3 with matplotlib, "
               "a warning without)")
      ->needs(out);
  auto* runs = cmd->add_option("--runs", a->runs, "Run N times with vars.seed = 1..N into DIR/run_K and average them in summary.json")
                   ->check(CLI::Range(1, 1000));
  cmd->add_option("--seeds", a->seeds,
                  "Run seeds A to B only (A-B, or A), a shard of a sweep: DIR/run_K and their mean in DIR/summary-A-B.json "
                  "(combine shards with `imanav report --merge`)")
      ->check([](const std::string& text) {
        try {
          parseSeedRange(text);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      })
      ->excludes(runs);
  cmd->add_option("--jobs", a->jobs, "With --runs or --seeds: run up to J seeds at once, each in its own process")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--no-table", [a](std::int64_t) { a->print_table = false; }, "Do not print the Table 2 layout")->group("");
  cmd->callback([&action, a] {
    action = [a] { return a->runs > 1 || !a->seeds.empty() ? runSeeds(*a) : runGraph(*a); };
  });
}

}  // namespace

const CommandRegistration kRegistration{"run", addRunCommand};

}  // namespace imanav::cli
