// The layered three-layer graph (strapdown, local_filter, reference_selector,
// ima_compensation, joint_filter as separate nodes) without truth: the joint
// filter aligns itself and starts every node through its feedback
// (kNavInitialState), the common sensor correction goes out on `correction`.
// On an uncalibrated array drive it must write the trajectory of
// three_layer_engine run with the same options, epoch by epoch, and the
// shipped configs/recorded/array_three_layer.yaml must run on a dataset.
#include <catch2/catch.hpp>

#include <string>

#include "imanav/runtime/run_summary.hpp"
#include "car_drive.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;
using Catch::Matchers::Contains;

namespace {

constexpr const char* kSim = R"(  sim:
    plugin: sim_ima
    params: {motion: car.yaml, calibration: errors.yaml, imu_count: 5, seed: "${seed}", gnss_rate_hz: 4,
             gnss_position_sigma: [0.02, 0.02, 0.04], gnss_velocity_sigma: [0.02, 0.02, 0.03]}
  metrics: {plugin: metrics}
  writer: {plugin: nav_writer, params: {producer: ins}}
)";

// `error_states` for both layer 1 and layer 3.
std::string layeredGraph(const std::string& error_states) {
  return std::string("graph: layered\nvars: {seed: 1}\nnodes:\n") + kSim + R"(  ins_{i}: {plugin: strapdown, count: 5, params: {imu_index: "{i}"}}
  local_{i+1}: {plugin: local_filter, count: 4, params: {imu_index: "{i+1}", error_states: )" + error_states + R"(}}
  reference: {plugin: reference_selector, params: {imu_count: 5}}
  ima: {plugin: ima_compensation, params: {imu_count: 5, switch_reference: true}}
  ins: {plugin: joint_filter, params: {imu_count: 5, initialization: align, error_states: )" + error_states + R"(}}
connections:
  - sim.imu[{i}] -> ins_{i}.imu
  - ins.feedback -> ins_{i}.reset
  - ins.correction -> ins_{i}.correction
  - ins_{i}.nav -> ima.nav[{i}]
  - sim.imu[{i+1}] -> local_{i+1}.imu
  - ins_{i+1}.nav -> local_{i+1}.nav
  - ins_{i}.nav -> reference.nav[{i}]
  - reference.reference -> local_{i+1}.reference
  - ima.reference -> reference.select
  - ins.feedback -> local_{i+1}.reset
  - ins.correction -> local_{i+1}.correction
  - local_{i+1}.local -> ima.local
  - sim.gnss -> ima.gnss
  - ins.feedback -> ima.reset
  - sim.gnss -> ins.gnss
  - sim.imu -> ins.imu
  - ima.ima -> ins.ima
  - ima.compensated -> ins.compensated
  - sim.truth -> metrics.truth
  - ins.nav -> metrics.nav
  - ins.nav -> writer.nav
)";
}

std::string engineGraph(const std::string& error_states) {
  return std::string("graph: engine\nvars: {seed: 1}\nnodes:\n") + kSim +
         "  ins: {plugin: three_layer_engine, params: {imu_count: 5, initialization: align, error_states: " + error_states +
         R"(}}
connections:
  - sim.gnss -> ins.gnss
  - sim.imu -> ins.imu
  - sim.truth -> metrics.truth
  - ins.nav -> metrics.nav
  - ins.nav -> writer.nav
)";
}

fs::path arrayDrive(const std::string& name) {
  const auto dir = freshDir(name);
  writeFile(dir / "car.yaml", kCarDrive);
  writeFile(dir / "errors.yaml", arrayErrors());
  return dir;
}

double value(const fs::path& out, const char* key) {
  return readRunSummary((out / "summary.json").string()).pipelines.at("ins").values.at(key);
}

}  // namespace

TEST_CASE("the layered three-layer graph aligns itself and writes the engine's trajectory", "[initialization][layers]") {
  const auto error_states = GENERATE(std::string("biases"), std::string("navigation"));
  const int seed = GENERATE(1, 2);
  const auto dir = arrayDrive("layered_align_" + error_states + std::to_string(seed));
  const std::vector<std::string> sets{"vars.seed=" + std::to_string(seed)};
  runGraph(dir, layeredGraph(error_states), dir / "layered", sets);
  runGraph(dir, engineGraph(error_states), dir / "engine", sets);
  const std::string layered = readFile(dir / "layered" / "ins.csv");
  INFO(error_states << ", seed " << seed << ": horizontal RMSE layered " << value(dir / "layered", "horizontal_rmse")
                    << " m, engine " << value(dir / "engine", "horizontal_rmse") << " m");
  // The alignment ends once moving (after the 30 s static start): fewer rows
  // than the 110 s drive's 11,000 epochs, but most of them.
  REQUIRE(lineCount(dir / "layered" / "ins.csv") > 6000);
  REQUIRE(lineCount(dir / "layered" / "ins.csv") < 10000);
  CHECK(layered == readFile(dir / "engine" / "ins.csv"));
  CHECK(value(dir / "layered", "horizontal_rmse") < 0.15);
}

TEST_CASE("the layered graph started from the config writes the engine's trajectory", "[initialization][layers]") {
  const auto dir = arrayDrive("layered_config");
  // The drive's true start (roll, pitch, yaw: the same numbers as car.yaml's, docs/fusion.md).
  const std::string config = "config, initial_latitude: 30.5 deg, initial_longitude: 114.3 deg, initial_height: 25 m, "
                             "initial_attitude: [-2 deg, 1.5 deg, -60 deg]";
  auto withConfig = [&](std::string graph) {
    const std::string align = "initialization: align";
    graph.replace(graph.find(align), align.size(), "initialization: " + config);
    return graph;
  };
  runGraph(dir, withConfig(layeredGraph("biases")), dir / "layered");
  runGraph(dir, withConfig(engineGraph("biases")), dir / "engine");
  INFO("horizontal RMSE layered " << value(dir / "layered", "horizontal_rmse") << " m, engine "
                                  << value(dir / "engine", "horizontal_rmse") << " m");
  REQUIRE(lineCount(dir / "layered" / "ins.csv") > 10900);
  CHECK(readFile(dir / "layered" / "ins.csv") == readFile(dir / "engine" / "ins.csv"));
  CHECK(value(dir / "layered", "horizontal_rmse") < 0.15);
}

TEST_CASE("a local filter left without the joint filter's feedback says how to start it", "[initialization][layers]") {
  const auto dir = arrayDrive("layered_unstarted");
  std::string graph = layeredGraph("biases");
  const std::string feedback = "  - ins.feedback -> local_{i+1}.reset\n";
  graph.erase(graph.find(feedback), feedback.size());
  CHECK_THROWS_WITH(runGraph(dir, graph, dir / "out"),
                    Contains("local_filter 'local_1' was never initialised") && Contains("joint filter's feedback"));
}

TEST_CASE("configs/recorded/array_three_layer.yaml runs on a simulated array dataset", "[initialization][layers]") {
  const auto dir = arrayDrive("recorded_array");
  REQUIRE(runImanav("sim " + (dir / "car.yaml").string() + " --calibration " + (dir / "errors.yaml").string() +
                    " --imus 5 --seed 3 --gnss-rate 4 --out " + (dir / "array").string()) == 0);
  const std::string config = std::string(IMANAV_SOURCE_DIR) + "/configs/recorded/array_three_layer.yaml";
  REQUIRE(runImanav("run " + config + " --out " + (dir / "out").string() + " --set nodes.replay.params.path=" +
                    (dir / "array").string()) == 0);
  CHECK(lineCount(dir / "out" / "three_layer.csv") > 1000);
  const std::string log = readFile(dir / "out" / "log.txt");
  CHECK_THAT(log, Contains("initial state: align"));
  CHECK_THAT(log, Contains("started from 'three_layer' (initial state)"));
}
