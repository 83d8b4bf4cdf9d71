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

// Runs configs/paper/<cfg> (or the graph file cfg, if absolute) in this
// process over `seconds` of flight into out.
void runPaperGraph(const std::string& cfg, const fs::path& out, std::vector<std::string> sets, double seconds) {
  static imanav::PluginRegistry registry;
  static const bool loaded = [] {
    std::vector<std::string> errors;
    registry.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
    return errors.empty();
  }();
  REQUIRE(loaded);
  fs::create_directories(out);
  sets.push_back("vars.duration=" + std::to_string(seconds));
  sets.push_back("nodes.metrics.params.series=false");
  const std::string file = fs::path(cfg).is_absolute() ? cfg : std::string(IMANAV_SOURCE_DIR) + "/configs/paper/" + cfg;
  const imanav::GraphSpec spec = imanav::loadGraphSpec(file, sets);
  auto graph = imanav::Graph::build(spec, registry, imanav::BuildOptions{out.string(), "warn"});
  const imanav::RunStats stats = imanav::makeExecutor(spec.executor)->run(*graph);
  CHECK(stats.dropped == 0);
}

struct Row {
  double t = 0.0;
  unsigned flags = 0;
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
    const std::size_t last = line.rfind(',');
    row.imus_used = std::stoi(line.substr(last + 1));
    const std::size_t before = line.rfind(',', last - 1);
    row.flags = static_cast<unsigned>(std::stoul(line.substr(before + 1, last - before - 1)));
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

TEST_CASE("on a faulty reference IMU the layered graph switches the reference as the engine does", "[layers][fault]") {
  // A 0.5 deg/s yaw-rate bias step on the reference IMU 0 at 20 s: every
  // local filter's innovations go out of gate together, so layer 2 isolates
  // the reference and switches to another IMU; the reference_selector hands
  // the local filters the new reference's solution and they restart from the
  // measured difference. The single-node engine runs the same classes.
  const fs::path out = freshDir("layered-reference-fault");
  const std::vector<std::string> fault = {"nodes.sim.params.fault_imu=0", "nodes.sim.params.fault_time=20",
                                          "nodes.sim.params.fault_gyro_bias=[0, 0, 0.00872665]"};
  // three_layer.yaml with the reference selector's output written too.
  const fs::path graph = imanav::test::writeFile(
      out / "with_reference.yaml", "include: " + std::string(IMANAV_SOURCE_DIR) +
                                       "/configs/paper/three_layer.yaml\nconnections:\n  - reference.reference -> writer.nav\n");
  runPaperGraph(graph.string(), out / "layered", fault, 60.0);
  runPaperGraph("three_layer_engine.yaml", out / "engine", fault, 60.0);
  runPaperGraph("three_layer.yaml", out / "clean", {}, 60.0);
  std::vector<std::string> no_switch = fault;
  no_switch.push_back("nodes.ima.params.switch_reference=false");
  runPaperGraph(graph.string(), out / "no_switch", no_switch, 60.0);
  CHECK(readFile(out / "layered" / "three_layer.csv") == readFile(out / "engine" / "three_layer.csv"));
  // The selector's output says when the reference changed (flag
  // reference_switched, 128): once, right after the isolation.
  std::vector<double> switched;
  for (const Row& r : rows(out / "layered" / "reference.csv"))
    if (r.flags & 128u) switched.push_back(r.t);
  REQUIRE(switched.size() == 1);
  WARN("reference switched at " << switched[0] << " s");
  for (const Row& r : rows(out / "no_switch" / "reference.csv")) CHECK((r.flags & 128u) == 0);
  double first_degraded = -1.0;
  for (const Row& r : rows(out / "layered" / "three_layer.csv"))
    if (first_degraded < 0.0 && r.imus_used < 5) first_degraded = r.t;
  WARN("reference IMU 0 isolated at " << first_degraded << " s");
  CHECK(first_degraded >= 20.0);
  CHECK(first_degraded < 25.0);
  CHECK(switched[0] > first_degraded);
  CHECK(switched[0] < first_degraded + 0.015);
  const double v_clean = summaryValue(out / "clean", "three_layer", "velocity_rmse");
  const double v_fault = summaryValue(out / "layered", "three_layer", "velocity_rmse");
  const double v_stay = summaryValue(out / "no_switch", "three_layer", "velocity_rmse");
  WARN("velocity RMSE: fault-free " << v_clean << " m/s, reference switched " << v_fault
                                    << " m/s, reference isolated but kept as layer 1's reference " << v_stay << " m/s");
  CHECK(v_fault < 1.5 * v_clean);
  // Measured: kept as layer 1's reference, the isolated IMU's error cancels
  // in eq. (22) as well (X_i follows nav_i - nav_0 to R_s), so here the
  // switch changes the accuracy by less than 1e-6 m/s (docs/layers.md).
  CHECK(v_stay < 1.5 * v_clean);
}
