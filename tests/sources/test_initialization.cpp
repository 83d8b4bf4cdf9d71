// single_imu_gps without truth: the initial state from the config or from the
// alignment on the data (docs/fusion.md, "Initialisation without truth"), on
// a simulated car drive with an uncalibrated, biased MEMS IMU.
#include <catch2/catch.hpp>

#include <string>

#include "imanav/runtime/run_summary.hpp"
#include "car_drive.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;
using Catch::Matchers::Contains;

namespace {

// Turn-on biases of an industrial MEMS IMU, no scale or axis errors.
constexpr const char* kTrueErrors = R"(imus:
  - name: car
    accel: {bias: {value: [5, -8, 10], unit: mg}}
    gyro: {bias: {value: [300, -200, 150], unit: deg/h}}
)";

// The 5-IMU array drive (arrayErrors()) into `plugin` with `params`, scored
// by a metrics node; truth_init: sim.truth -> ins.init.
std::string arrayGraph(const std::string& plugin, const std::string& params, bool truth_init) {
  return R"(graph: array
nodes:
  sim:
    plugin: sim_ima
    params: {motion: car.yaml, calibration: errors.yaml, imu_count: 5, seed: 4, gnss_rate_hz: 4,
             gnss_position_sigma: [0.02, 0.02, 0.04], gnss_velocity_sigma: [0.02, 0.02, 0.03]}
  ins:
    plugin: )" + plugin + R"(
    params: {imu_count: 5, calibration: "", )" + params + R"(}
  metrics: {plugin: metrics}
connections:
  - sim.gnss -> ins.gnss
  - sim.imu -> ins.imu
  - sim.truth -> metrics.truth
  - ins.nav -> metrics.nav
)" + (truth_init ? "  - sim.truth -> ins.init\n" : "");
}

std::string graph(const std::string& ins_params, bool truth_init) {
  return std::string(R"(graph: car
nodes:
  sim:
    plugin: sim_ima
    params: {motion: car.yaml, calibration: errors.yaml, imu_count: 1, seed: "${seed}", gnss_rate_hz: 4,
             gnss_position_sigma: [0.02, 0.02, 0.04], gnss_velocity_sigma: [0.02, 0.02, 0.03]}
  ins:
    plugin: single_imu_gps
    params: {calibration: "", noise: "builtin:calibration/mems-noise.yaml", noise_scale: 1.0)") +
         (ins_params.empty() ? "" : ", " + ins_params) + R"(}
  metrics: {plugin: metrics}
connections:
  - sim.gnss -> ins.gnss
  - sim.imu[0] -> ins.imu
  - sim.truth -> metrics.truth
  - ins.nav -> metrics.nav
)" + (truth_init ? "  - sim.truth -> ins.init\n" : "") + "vars: {seed: 1}\n";
}

PipelineSummary run(const std::string& name, const std::string& ins_params, bool truth_init, int seed) {
  const auto dir = freshDir("init_" + name);
  writeFile(dir / "car.yaml", kCarDrive);
  writeFile(dir / "errors.yaml", kTrueErrors);
  runGraph(dir, graph(ins_params, truth_init), dir / "out", {"vars.seed=" + std::to_string(seed)});
  const RunSummary s = readRunSummary((dir / "out" / "summary.json").string());
  REQUIRE(s.pipelines.count("ins") == 1);
  return s.pipelines.at("ins");
}

}  // namespace

TEST_CASE("single_imu_gps aligns itself on recorded-like data and navigates as well as from the truth",
          "[initialization]") {
  for (int seed : {1, 2, 3}) {
    const PipelineSummary truth = run("truth", "initialization: input", true, seed);
    const PipelineSummary aligned = run("aligned", "initialization: align", false, seed);
    const PipelineSummary config =
        run("config", "initial_latitude: 30.5 deg, initial_longitude: 114.3 deg, initial_height: 25 m, "
                      "initial_attitude: [-2 deg, 1.5 deg, -60 deg], initial_attitude_sigma: [0.5 deg, 0.5 deg, 1 deg], "
                      "initial_position_sigma: [0.1, 0.1, 0.1]", false, seed);
    const double h_truth = truth.values.at("horizontal_rmse");
    const double h_aligned = aligned.values.at("horizontal_rmse");
    const double h_config = config.values.at("horizontal_rmse");
    INFO("seed " << seed << ": horizontal RMSE truth-initialised " << h_truth << " m, aligned " << h_aligned
                 << " m, from the config " << h_config << " m; attitude RMSE " << truth.values.at("attitude_rmse")
                 << " / " << aligned.values.at("attitude_rmse") << " / " << config.values.at("attitude_rmse"));
    // The aligned run starts when the car moves (about 31 s): fewer solutions.
    CHECK(aligned.values.at("samples") < truth.values.at("samples") - 2500);
    CHECK(aligned.values.at("samples") > truth.values.at("samples") - 4000);
    // The alignment also removes the gyro bias it saw on the static start,
    // which the 9-state filter cannot estimate (docs/fusion.md); the runs
    // started from the truth or the config carry the full 300 deg/h.
    CHECK(h_aligned < 0.15);
    CHECK(aligned.values.at("attitude_rmse") < 0.03);
    CHECK(aligned.values.at("velocity_rmse") < 0.2);
    // The config gives the truth's start (with its own sigmas): the same navigation.
    CHECK(h_config == Approx(h_truth).epsilon(0.25));
  }
}

TEST_CASE("single_imu_gps: where the initial state comes from is checked when the graph is built",
          "[initialization]") {
  const auto dir = freshDir("init_errors");
  writeFile(dir / "car.yaml", kCarDrive);
  writeFile(dir / "errors.yaml", kTrueErrors);
  auto build = [&](const std::string& params, bool truth_init) {
    const std::string file = writeFile(dir / "graph.yaml", graph(params, truth_init));
    return Graph::build(loadGraphSpec(file), builtinPlugins(), BuildOptions{(dir / "out").string(), "warn"});
  };
  CHECK_THROWS_WITH(build("initialization: input", false), Contains("initialization 'input' needs its init input connected"));
  CHECK_THROWS_WITH(build("initialization: align", true), Contains("init is connected but initialization is 'align'"));
  CHECK_THROWS_WITH(build("initialization: config, initial_latitude: 30 deg", false), Contains("initialization 'config' needs initial_longitude"));
  CHECK_THROWS_WITH(build("initial_latitude: 30 deg, initial_longitude: 1 deg, initial_height: 0, initial_attitude: [0, 0]", false),
                    Contains("'initial_attitude' needs 3 values"));
  CHECK_NOTHROW(build("", false));  // auto: the alignment
  CHECK_NOTHROW(build("", true));   // auto: the init input
}

TEST_CASE("virtual_imu_gps aligns itself on an uncalibrated array drive", "[initialization]") {
  const auto dir = freshDir("init_virtual");
  writeFile(dir / "car.yaml", kCarDrive);
  writeFile(dir / "errors.yaml", arrayErrors());
  auto graphFor = [](bool truth_init) {
    return arrayGraph("virtual_imu_gps", std::string("initialization: ") + (truth_init ? "input" : "align"), truth_init);
  };
  runGraph(dir, graphFor(false), dir / "aligned");
  runGraph(dir, graphFor(true), dir / "truth");
  const auto aligned = readRunSummary((dir / "aligned" / "summary.json").string()).pipelines.at("ins");
  const auto truth = readRunSummary((dir / "truth" / "summary.json").string()).pipelines.at("ins");
  INFO("horizontal RMSE aligned " << aligned.values.at("horizontal_rmse") << " m, from the truth "
                                  << truth.values.at("horizontal_rmse") << " m; attitude RMSE "
                                  << aligned.values.at("attitude_rmse") << " / " << truth.values.at("attitude_rmse"));
  CHECK(aligned.values.at("samples") < truth.values.at("samples") - 2500);
  CHECK(aligned.values.at("horizontal_rmse") < 0.15);
  CHECK(aligned.values.at("attitude_rmse") < 0.03);
}

TEST_CASE("three_layer_engine aligns itself on an uncalibrated array drive", "[initialization]") {
  const auto dir = freshDir("init_three_layer");
  writeFile(dir / "car.yaml", kCarDrive);
  writeFile(dir / "errors.yaml", arrayErrors());
  auto graphFor = [](const std::string& init) {
    return arrayGraph("three_layer_engine", init, init.find("input") != std::string::npos);
  };
  // As a user runs it (the log is read below).
  writeFile(dir / "aligned.yaml", graphFor("initialization: align"));
  REQUIRE(runImanav("run " + (dir / "aligned.yaml").string() + " --out " + (dir / "aligned").string()) == 0);
  runGraph(dir, graphFor("initialization: input"), dir / "truth");
  runGraph(dir, graphFor("initialization: align, error_states: navigation"), dir / "nav9");
  auto summary = [&](const char* run) { return readRunSummary((dir / run / "summary.json").string()).pipelines.at("ins"); };
  const auto aligned = summary("aligned"), truth = summary("truth"), nav9 = summary("nav9");
  INFO("horizontal RMSE aligned " << aligned.values.at("horizontal_rmse") << " m, from the truth "
                                  << truth.values.at("horizontal_rmse") << " m, aligned with 9 states "
                                  << nav9.values.at("horizontal_rmse") << " m; attitude RMSE "
                                  << aligned.values.at("attitude_rmse") << " / " << truth.values.at("attitude_rmse")
                                  << " / " << nav9.values.at("attitude_rmse"));
  CHECK(aligned.values.at("samples") < truth.values.at("samples") - 2500);
  CHECK(aligned.values.at("horizontal_rmse") < 0.15);
  CHECK(aligned.values.at("attitude_rmse") < 0.03);
  const std::string log = readFile(dir / "aligned" / "log.txt");
  CHECK_THAT(log, Contains("layer 3 error state: biases (15 states)"));
  CHECK_THAT(log, Contains("sensor errors removed at the end"));
}
