// The shipped three-layer graphs (configs/paper/three_layer*.yaml: the layer
// node plugins strapdown, local_filter, ima_compensation, joint_filter) run
// in-process through the runtime, against the single-node composition of
// the same layer classes (three_layer_engine.yaml) and on a faulty IMU.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"
#include "imanav/runtime/graph_spec.hpp"
#include "imanav/runtime/plugin_registry.hpp"
#include "imanav/runtime/run_summary.hpp"
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using imanav::test::freshDir;
using imanav::test::readFile;

// Runs configs/paper/<cfg> in this process over `seconds` of flight into out.
void runPaperGraph(const std::string& cfg, const fs::path& out, std::vector<std::string> sets, double seconds) {
  static imanav::PluginRegistry registry;
  static const bool loaded = [] {
    std::vector<std::string> errors;
    registry.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
    return errors.empty();
  }();
  REQUIRE(loaded);
  sets.push_back("vars.duration=" + std::to_string(seconds));
  sets.push_back("nodes.metrics.params.series=false");
  const imanav::GraphSpec spec = imanav::loadGraphSpec(std::string(IMANAV_SOURCE_DIR) + "/configs/paper/" + cfg, sets);
  auto graph = imanav::Graph::build(spec, registry, imanav::BuildOptions{out.string(), "warn"});
  const imanav::RunStats stats = imanav::makeExecutor(spec.executor)->run(*graph);
  CHECK(stats.dropped == 0);
}

struct Row {
  double t = 0.0;
  int imus_used = 0;
};

// t_s and imus_used of every row of a nav_writer CSV.
std::vector<Row> rows(const fs::path& csv) {
  std::istringstream in(readFile(csv));
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> r;
  while (std::getline(in, line)) {
    Row row;
    row.t = std::stod(line.substr(0, line.find(',')));
    row.imus_used = std::stoi(line.substr(line.rfind(',') + 1));
    r.push_back(row);
  }
  return r;
}

double summaryValue(const fs::path& out, const std::string& pipeline, const std::string& key) {
  const imanav::RunSummary s = imanav::readRunSummary((out / "summary.json").string());
  const auto p = s.pipelines.find(pipeline);
  REQUIRE(p != s.pipelines.end());
  const auto v = p->second.values.find(key);
  REQUIRE(v != p->second.values.end());
  return v->second;
}

}  // namespace

TEST_CASE("the layered graph writes the single-node engine's trajectory, epoch by epoch", "[layers]") {
  // Both run the same layer classes in the same order: the solutions are
  // bit-identical at every epoch, closed loop and faithful.
  const fs::path out = freshDir("layered-inprocess");
  runPaperGraph("three_layer.yaml", out / "layered", {}, 60.0);
  runPaperGraph("three_layer_engine.yaml", out / "engine", {}, 60.0);
  runPaperGraph("three_layer_faithful.yaml", out / "faithful", {}, 60.0);
  runPaperGraph("three_layer_engine.yaml", out / "engine_faithful",
                {"nodes.three_layer.params.mode=faithful", "nodes.three_layer.params.fault_detection=false"}, 60.0);
  const std::string layered = readFile(out / "layered" / "three_layer.csv");
  REQUIRE(rows(out / "layered" / "three_layer.csv").size() >= 5999);
  CHECK(layered == readFile(out / "engine" / "three_layer.csv"));
  const std::string faithful = readFile(out / "faithful" / "three_layer_faithful.csv");
  REQUIRE(rows(out / "faithful" / "three_layer_faithful.csv").size() >= 5999);
  CHECK(faithful == readFile(out / "engine_faithful" / "three_layer.csv"));
}

TEST_CASE("the layered graph isolates a faulty IMU and keeps its accuracy", "[layers][fault]") {
  // A 0.5 deg/s gyro bias step on IMU 3 at 30 s (sim_ima's fault injection):
  // layer 2 must exclude it within a second, the solution must say so
  // (imus_used 4) and stay about as good as without the fault.
  const fs::path out = freshDir("layered-fault");
  const std::vector<std::string> fault = {"nodes.sim.params.fault_imu=3", "nodes.sim.params.fault_time=30",
                                          "nodes.sim.params.fault_gyro_bias=[0.00872665, 0, 0]"};
  runPaperGraph("three_layer.yaml", out / "clean", {}, 60.0);
  runPaperGraph("three_layer.yaml", out / "fault", fault, 60.0);
  std::vector<std::string> off = fault;
  off.push_back("nodes.ima.params.fault_detection=false");
  runPaperGraph("three_layer.yaml", out / "off", off, 60.0);
  double first_degraded = -1.0;
  for (const Row& r : rows(out / "fault" / "three_layer.csv")) {
    if (first_degraded < 0.0 && r.imus_used < 5) first_degraded = r.t;
    if (first_degraded >= 0.0) CHECK(r.imus_used == 4);
  }
  WARN("IMU 3 excluded at " << first_degraded << " s");
  CHECK(first_degraded >= 30.0);
  CHECK(first_degraded < 31.0);
  for (const Row& r : rows(out / "clean" / "three_layer.csv")) CHECK(r.imus_used == 5);
  const double v_clean = summaryValue(out / "clean", "three_layer", "velocity_rmse");
  const double v_fault = summaryValue(out / "fault", "three_layer", "velocity_rmse");
  const double v_off = summaryValue(out / "off", "three_layer", "velocity_rmse");
  WARN("velocity RMSE: fault-free " << v_clean << ", isolated " << v_fault << ", without isolation " << v_off << " m/s");
  CHECK(v_fault < 1.2 * v_clean);
  CHECK(v_off > v_fault);
}
