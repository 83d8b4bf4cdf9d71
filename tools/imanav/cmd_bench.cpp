// `imanav bench`: wall time and real-time factor of the paper pipeline
// (configs/paper/three_layer.yaml: simulator -> the layer nodes, every
// filter a UKF -> metrics) for several array sizes, the fusion cost per IMU
// epoch with the simulator's own cost subtracted, and the time per epoch of
// each layer (mechanizations, layer 1, layer 2, layer 3) from a profiled run.
// `--handover`: the cost of handing a message over instead, between threads
// (the same pipeline on the threaded executor against the deterministic
// one, per delivered message) and between processes over DDS, by phase
// (bench_handover.hpp).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "bench_handover.hpp"
#include "commands.hpp"
#include "imanav/runtime/data_files.hpp"
#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"
#include "imanav/runtime/logging.hpp"

namespace imanav::cli {

namespace {

namespace fs = std::filesystem;

struct BenchArgs {
  std::vector<int> imus;
  double duration = 600;
  std::string filter = "ukf";
  std::vector<std::string> sets;  // --set on the pipeline (after --filter)
  bool json = false;
  bool handover = false;
  HandoverOptions dds;
  std::vector<std::string> publisher;  // --handover-publisher: the writer process of the DDS part
};

// The layers of Fig. 2 by plugin, in the order they are reported (layer 1:
// the local filters and the reference selector that feeds them).
const char* const kLayers[][2] = {{"strapdown", "mechanization"},
                                  {"local_filter", "layer1"},
                                  {"ima_compensation", "layer2"},
                                  {"joint_filter", "layer3"}};
constexpr int kLayerCount = 4;

int layerOf(const std::string& plugin) {
  if (plugin == "reference_selector") return 1;
  for (int l = 0; l < kLayerCount; ++l)
    if (plugin == kLayers[l][0]) return l;
  return -1;
}

struct Timing {
  double wall_s = 0;
  double data_s = 0;
  std::uint64_t delivered = 0;
  double layer_s[kLayerCount] = {};  // profiled runs only
};

Timing timeGraph(const std::string& file, const std::vector<std::string>& sets, PluginRegistry& registry,
                 bool profile = false) {
  const GraphSpec spec = loadGraphSpec(file, sets);
  auto graph = Graph::build(spec, registry, BuildOptions{{}, "error"});
  RunOptions options;
  options.profile = profile;
  const RunStats s = makeExecutor(spec.executor)->run(*graph, options);
  Timing t{s.wall_seconds, toSeconds(s.last_time - s.first_time), s.delivered, {}};
  for (std::size_t i = 0; i < s.node_seconds.size(); ++i)
    if (const int l = layerOf(graph->nodes()[i].plugin->name); l >= 0) t.layer_s[l] += s.node_seconds[i];
  return t;
}

// The paper pipeline on the threaded executor with a thread per node (a
// bounded queue per connection, watermarks) against the deterministic one
// (one thread, one queue): the difference per delivered message is what
// handing a message to another thread costs on this machine, net of any
// parallelism.
void benchThreadHandover(const std::string& pipeline, const std::vector<int>& sizes, const BenchArgs& a,
                         PluginRegistry& registry) {
  if (!a.json) {
    std::printf("hand-over in one process: paper pipeline (%s), %.0f s of data, threaded vs deterministic executor\n",
                a.filter.c_str(), a.duration);
    std::printf("%6s %10s %14s %14s %16s %22s\n", "imus", "messages", "determ. [s]", "threaded [s]",
                "determ. [us/msg]", "hand-over [us/msg]");
  }
  for (int n : sizes) {
    std::vector<std::string> sets = {"vars.imus=" + std::to_string(n), "vars.duration=" + std::to_string(a.duration),
                                     "nodes.three_layer.params.filter=" + a.filter,
                                     "nodes.local_{i+1}.params.filter=" + a.filter};
    sets.insert(sets.end(), a.sets.begin(), a.sets.end());
    const Timing det = timeGraph(pipeline, sets, registry);
    sets.push_back("executor.type=threaded");
    for (const char* node : {"sim", "ins_{i}", "local_{i+1}", "reference", "ima", "three_layer", "metrics", "writer"})
      sets.push_back(std::string("nodes.") + node + ".thread=" + node);
    const Timing thr = timeGraph(pipeline, sets, registry);
    if (thr.delivered != det.delivered) {
      throw std::runtime_error("bench: the threaded run delivered " + std::to_string(thr.delivered) +
                               " messages, the deterministic one " + std::to_string(det.delivered));
    }
    const double msgs = static_cast<double>(det.delivered);
    const double det_us = msgs > 0 ? det.wall_s / msgs * 1e6 : 0.0;
    const double handover_us = msgs > 0 ? (thr.wall_s - det.wall_s) / msgs * 1e6 : 0.0;
    if (a.json) {
      std::printf("{\"handover\": \"threads\", \"imus\": %d, \"messages\": %llu, \"deterministic_s\": %.6f, "
                  "\"threaded_s\": %.6f, \"deterministic_us_per_message\": %.4f, \"handover_us_per_message\": %.4f}\n",
                  n, static_cast<unsigned long long>(det.delivered), det.wall_s, thr.wall_s, det_us, handover_us);
    } else {
      std::printf("%6d %10llu %14.3f %14.3f %16.3f %22.3f\n", n, static_cast<unsigned long long>(det.delivered),
                  det.wall_s, thr.wall_s, det_us, handover_us);
    }
    std::fflush(stdout);
  }
}

int runBench(const BenchArgs& a) {
  if (!a.publisher.empty()) return runHandoverPublisher(a.publisher);
  const std::string pipeline = findConfigFile("paper/three_layer.yaml");
  if (pipeline.empty()) throw std::runtime_error("configs/paper/three_layer.yaml not found (" + configSearchPathText() + ")");
  const fs::path scratch = fs::temp_directory_path() / ("imanav-bench-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::string sim_only = (scratch / "sim-only.yaml").string();
  std::ofstream(sim_only) << "include: " << (fs::path(pipeline).parent_path() / "base.yaml").string() << "\n"
                          << "graph: bench-simulator\nconnections:\n  - sim.truth -> metrics.truth\n  - sim.truth -> metrics.nav\n  - sim.truth -> writer.nav\n";
  logging::configure("error");
  PluginRegistry registry;
  loadDefaultPlugins(registry, true);
  const std::vector<int> sizes = a.imus.empty() ? std::vector<int>{5, 16, 32} : a.imus;
  if (a.handover) {
    benchThreadHandover(pipeline, a.imus.empty() ? std::vector<int>{5} : a.imus, a, registry);
    std::error_code ec;
    fs::remove_all(scratch, ec);
    HandoverOptions dds = a.dds;
    dds.json = a.json;
    return runDdsHandoverBench(dds);
  }
  if (!a.json) {
    std::printf("paper pipeline (%s in every layer), %.0f s of data at 100 Hz, one thread\n", a.filter.c_str(), a.duration);
    std::printf("%6s %10s %12s %14s %18s | %s\n", "imus", "wall [s]", "real time x", "simulator [s]", "fusion [us/epoch]",
                "us/epoch (profiled run): mechanization, layer 1, layer 2, layer 3");
  }
  for (int n : sizes) {
    const std::vector<std::string> common = {"vars.imus=" + std::to_string(n), "vars.duration=" + std::to_string(a.duration)};
    std::vector<std::string> full = common;
    full.push_back("nodes.three_layer.params.filter=" + a.filter);
    full.push_back("nodes.local_{i+1}.params.filter=" + a.filter);
    full.insert(full.end(), a.sets.begin(), a.sets.end());
    const Timing whole = timeGraph(pipeline, full, registry);
    const Timing sim = timeGraph(sim_only, common, registry);
    const Timing layers = timeGraph(pipeline, full, registry, true);
    const double epochs = whole.data_s * 100.0;
    const double fusion_us = epochs > 0 ? (whole.wall_s - sim.wall_s) / epochs * 1e6 : 0.0;
    const double rtf = whole.wall_s > 0 ? whole.data_s / whole.wall_s : 0.0;
    double layer_us[kLayerCount];
    for (int l = 0; l < kLayerCount; ++l) layer_us[l] = epochs > 0 ? layers.layer_s[l] / epochs * 1e6 : 0.0;
    if (a.json) {
      std::printf("{\"imus\": %d, \"wall_s\": %.6f, \"real_time_factor\": %.3f, \"simulator_s\": %.6f, \"fusion_us_per_epoch\": %.3f, "
                  "\"layer_us_per_epoch\": {",
                  n, whole.wall_s, rtf, sim.wall_s, fusion_us);
      for (int l = 0; l < kLayerCount; ++l) std::printf("%s\"%s\": %.3f", l ? ", " : "", kLayers[l][1], layer_us[l]);
      std::printf("}}\n");
    } else {
      std::printf("%6d %10.3f %12.1f %14.3f %18.1f | %.1f, %.1f, %.1f, %.1f\n", n, whole.wall_s, rtf, sim.wall_s, fusion_us,
                  layer_us[0], layer_us[1], layer_us[2], layer_us[3]);
    }
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return kExitOk;
}

void addBenchCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("bench", "Time the paper pipeline for several IMU counts");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("--imus", a->imus, "IMU counts to time (default: 5 16 32)")->check(CLI::Range(2, 64));
  auto* duration = cmd->add_option("--duration", a->duration, "Seconds of the paper flight (default 600; 60 with --handover)")
                       ->check(CLI::Range(1.0, 600.0));
  cmd->add_option("--filter", a->filter, "Filter plugin of every layer (default ukf)");
  cmd->add_option("--set", a->sets,
                  "KEY=VALUE override of configs/paper/three_layer.yaml, repeatable (e.g. "
                  "\"nodes.local_{i+1}.params.filter_params={closed_form_linear_update: false}\")");
  cmd->add_flag("--json", a->json, "One JSON object per IMU count");
  cmd->add_flag("--handover", a->handover,
                "Per-message hand-over cost instead: between threads (threaded vs deterministic executor, --imus "
                "default 5) and between two processes over DDS by phase (codec, write, take, waiting)");
  cmd->add_option("--count", a->dds.count, "With --handover: DDS samples per latency and take test (default 2000)")
      ->check(CLI::Range(10, 1000000));
  cmd->add_option("--rate", a->dds.rate, "With --handover: Hz of the DDS latency tests (default 1000)")
      ->check(CLI::Range(1.0, 100000.0));
  cmd->add_option("--burst", a->dds.burst, "With --handover: samples of the DDS throughput test (default 50000)")
      ->check(CLI::Range(10, 10000000));
  cmd->add_option("--handover-publisher", a->publisher, "The writer process of --handover")->expected(8)->group("");
  cmd->callback([&action, a, duration] {
    if (a->handover && duration->count() == 0) a->duration = 60;
    action = [a] { return runBench(*a); };
  });
}

const CommandRegistration kRegistration{"bench", addBenchCommand};

}  // namespace

}  // namespace imanav::cli
