// `imanav sim`: writes a simulated dataset folder. It runs the shipped graph
// configs/demo/sim-dataset.yaml (sim_ima -> dataset_writer) with the options
// turned into --set overrides, so `imanav run` of that graph with the same
// overrides produces the same files.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "calibration_session.hpp"
#include "commands.hpp"
#include "imanav/runtime/data_files.hpp"
#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"
#include "imanav/runtime/logging.hpp"

namespace imanav::cli {

namespace {

namespace fs = std::filesystem;

struct SimArgs {
  std::string motion;
  std::string out;
  std::string calibration;
  std::string noise;
  std::string log_level = "warn";
  int imus = 5;
  long long seed = 1;
  bool no_errors = false;
  bool no_noise = false;
  double duration = -1.0;   // < 0: the whole motion definition
  double gnss_rate = -1.0;  // < 0: sim_ima's default
};

// A YAML double-quoted scalar.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string numberText(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Files given on the command line are relative to the working directory;
// "builtin:NAME" names a shipped config and is passed through.
std::string filePath(const std::string& value, const char* option) {
  if (value.rfind("builtin:", 0) == 0) return value;
  std::error_code ec;
  if (!fs::exists(value, ec)) {
    SourceLocation where;
    where.file = std::make_shared<const std::string>(std::string("<command line ") + option + ">");
    throw ConfigError(where, std::string(option) + ": file not found: " + value, "give an existing file or builtin:NAME");
  }
  return fs::absolute(value).lexically_normal().string();
}

std::size_t dataRows(const fs::path& file) {
  std::ifstream in(file);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(in, line)) ++lines;
  return lines > 0 ? lines - 1 : 0;
}

std::string description(const SimArgs& a, const std::string& motion, const std::string& calibration,
                        const std::string& noise, const std::string& version) {
  std::string d = "imanav sim (sim_ima " + version + "): motion=" + motion + " seed=" + std::to_string(a.seed) +
                  " imus=" + std::to_string(a.imus) + " calibration=" + (a.no_errors ? "none" : calibration) +
                  " noise=" + (a.no_noise ? "none" : noise) + " gnss_rate_hz=" +
                  (a.gnss_rate >= 0 ? numberText(a.gnss_rate) : std::string("1")) +
                  " duration_s=" + (a.duration >= 0 ? numberText(a.duration) : std::string("all"));
  return d;
}

int runSim(const SimArgs& a) {
  const std::string graph_file = findConfigFile("demo/sim-dataset.yaml");
  if (graph_file.empty()) {
    throw std::runtime_error("shipped graph demo/sim-dataset.yaml not found; searched " + configSearchPathText());
  }
  const std::string motion = a.motion.empty() ? "builtin:motion/paper-flight.yaml" : filePath(a.motion, "MOTION");
  const std::string calibration =
      a.calibration.empty() ? "builtin:calibration/paper-table1.yaml" : filePath(a.calibration, "--calibration");
  const std::string noise = a.noise.empty() ? "builtin:calibration/mems-noise.yaml" : filePath(a.noise, "--noise");
  fs::create_directories(a.out);
  const std::string out = fs::absolute(a.out).lexically_normal().string();

  logging::configure(a.log_level);
  PluginRegistry registry;
  loadDefaultPlugins(registry);
  const PluginDescriptor* sim = registry.find("sim_ima");
  if (!sim || !registry.find("dataset_writer")) {
    throw std::runtime_error("imanav sim needs the sim_ima and dataset_writer plugins, which were not found");
  }

  std::vector<std::string> sets = {
      "nodes.sim.params.motion=" + quoted(motion),
      "nodes.sim.params.imu_count=" + std::to_string(a.imus),
      "nodes.sim.params.seed=" + std::to_string(a.seed),
      "nodes.sim.params.calibration=" + quoted(calibration),
      "nodes.sim.params.noise=" + quoted(noise),
      "nodes.sim.params.apply_errors=" + std::string(a.no_errors ? "false" : "true"),
      "nodes.sim.params.apply_noise=" + std::string(a.no_noise ? "false" : "true"),
      "nodes.writer.params.dir=" + quoted(out),
      "nodes.writer.params.description=" + quoted(description(a, motion, calibration, noise, sim->version)),
  };
  if (a.duration >= 0) sets.push_back("nodes.sim.params.duration=" + numberText(a.duration));
  if (a.gnss_rate >= 0) sets.push_back("nodes.sim.params.gnss_rate_hz=" + numberText(a.gnss_rate));

  const GraphSpec spec = loadGraphSpec(graph_file, sets);
  auto graph = Graph::build(spec, registry, BuildOptions{out, a.log_level});
  const RunStats stats = makeExecutor(spec.executor)->run(*graph);
  if (stats.interrupted) return 130;

  const std::size_t samples = dataRows(fs::path(out) / "imu_0.csv");
  std::printf("imanav sim: %d IMUs x %zu samples, %zu GNSS fixes, %zu truth rows, %.3f s simulated in %.2f s -> %s\n",
              a.imus, samples, dataRows(fs::path(out) / "gnss.csv"), dataRows(fs::path(out) / "truth.csv"),
              toSeconds(stats.last_time - stats.first_time), stats.wall_seconds, out.c_str());
  return kExitOk;
}

void addSimCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("sim", "Simulate an IMU array flight and write it as a dataset folder");
  auto a = std::make_shared<SimArgs>();
  cmd->add_option("motion", a->motion, "Motion definition YAML (default: the paper's 600 s flight)");
  cmd->add_option("--out", a->out, "Dataset folder to write (created)")->required();
  cmd->add_option("--imus", a->imus, "Number of IMUs in the array")->check(CLI::Range(1, 64));
  cmd->add_option("--seed", a->seed, "Seed of the IMU and GNSS noise")->check(CLI::NonNegativeNumber);
  cmd->add_option("--calibration", a->calibration, "True deterministic errors (default: paper Table 1)");
  cmd->add_option("--noise", a->noise, "Stochastic error model (default: configs/calibration/mems-noise.yaml)");
  cmd->add_flag("--no-errors", a->no_errors, "No deterministic eq. (1) errors");
  cmd->add_flag("--no-noise", a->no_noise, "No stochastic errors");
  cmd->add_option("--duration", a->duration, "Stop after this many seconds")->check(CLI::NonNegativeNumber);
  cmd->add_option("--gnss-rate", a->gnss_rate, "GNSS fix rate in Hz (default 1, 0 = none)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--log-level", a->log_level, "trace, debug, info, warn (default), error, critical or off");
  auto cal = std::make_shared<CalibrationSessionArgs>();
  addCalibrationSessionOptions(cmd, *cal);
  cmd->callback([&action, a, cal] {
    if (cal->enabled) {
      cal->out = a->out;
      cal->calibration = a->calibration;
      cal->noise = a->noise;
      cal->seed = a->seed;
      cal->imus = a->imus;
      cal->no_errors = a->no_errors;
      cal->no_noise = a->no_noise;
      action = [cal] { return runCalibrationSession(*cal); };
      return;
    }
    action = [a] { return runSim(*a); };
  });
}

}  // namespace

const CommandRegistration kRegistration{"sim", addSimCommand};

}  // namespace imanav::cli
