// single_imu_gps with the vehicle constraints (docs/fusion.md, "Vehicle
// constraints (ZUPT, NHC)") switched on from the graph: the parameters with
// units, the log at start, the standstill starts and ends, the counts; off
// by default.
#include <catch2/catch.hpp>

#include <regex>
#include <string>

#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;
using Catch::Matchers::Contains;

namespace {

// Static start, a turn, a 10 s stop, a drive.
constexpr const char* kStopAndGo = R"(imu_rate: 100 Hz
initial: {latitude: 30.5 deg, longitude: 114.3 deg, height: 25 m, yaw: -60 deg, pitch: 1.5 deg, roll: -2 deg}
segments:
  - {type: static, duration: 30 s}
  - {type: accelerate, duration: 10 s, speed_change: 12 m/s}
  - {type: turn, duration: 15 s, heading_change: 90 deg}
  - {type: decelerate, duration: 10 s, speed_change: -12 m/s}
  - {type: static, duration: 10 s}
  - {type: accelerate, duration: 10 s, speed_change: 10 m/s}
  - {type: cruise, duration: 20 s}
)";

constexpr const char* kTrueErrors = R"(imus:
  - name: car
    accel: {bias: {value: [5, -8, 10], unit: mg}}
    gyro: {bias: {value: [300, -200, 150], unit: deg/h}}
)";

std::string graph(const std::string& ins_params) {
  return std::string(R"(graph: car
nodes:
  sim:
    plugin: sim_ima
    params: {motion: car.yaml, calibration: errors.yaml, imu_count: 1, seed: 1, gnss_rate_hz: 4,
             gnss_position_sigma: [0.02, 0.02, 0.04], gnss_velocity_sigma: [0.02, 0.02, 0.03]}
  ins:
    plugin: single_imu_gps
    params: {calibration: "", noise: "builtin:calibration/mems-noise.yaml", initialization: input)") +
         (ins_params.empty() ? "" : ", " + ins_params) + R"(}
  metrics: {plugin: metrics}
connections:
  - sim.gnss -> ins.gnss
  - sim.imu[0] -> ins.imu
  - sim.truth -> metrics.truth
  - sim.truth -> ins.init
  - ins.nav -> metrics.nav
)";
}

int run(const std::string& name, const std::string& ins_params, std::string& output) {
  const auto dir = freshDir("vehicle_" + name);
  writeFile(dir / "car.yaml", kStopAndGo);
  writeFile(dir / "errors.yaml", kTrueErrors);
  const std::string file = writeFile(dir / "graph.yaml", graph(ins_params));
  return runImanav("run " + file + " --out " + (dir / "out").string(), &output);
}

long count(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator());
}

}  // namespace

TEST_CASE("single_imu_gps: zupt and nhc from the graph, logged at start, per standstill and at the end",
          "[vehicle_params]") {
  std::string on;
  REQUIRE(run("on",
              "zupt: true, zupt_velocity_sigma: 2 cm/s, standstill_gyro_rms: 0.4 deg/s, nhc: true, "
              "nhc_period: 500 ms, nhc_max_turn_rate: 15 deg/s, mounting_rotation: [0 deg, 0.5 deg, 0 deg]",
              on) == 0);
  INFO(on);
  CHECK_THAT(on, Contains("vehicle constraints: ZUPT sigma 0.02 m/s every 0.1 s below 1 m/s"));
  CHECK_THAT(on, Contains("rms |w| <= 0.4 deg/s"));
  CHECK_THAT(on, Contains("NHC sigma 0.1 m/s every 0.5 s above 1 m/s and below 15 deg/s"));
  CHECK_THAT(on, Contains("mounting [roll, pitch, yaw] [0, 0.5, 0] deg, at the IMU"));
  // The static start (a window after t = 0) and the stop (65-75 s).
  CHECK_THAT(on, Contains("standstill detected at 1.010 s: ZUPT on"));
  CHECK(count(on, "standstill detected at 6[0-9]\\.[0-9]+ s: ZUPT on") == 1);
  CHECK(count(on, "moving again at 3[0-9]\\.[0-9]+ s: ZUPT off") == 1);
  CHECK(count(on, "moving again at 7[5-9]\\.[0-9]+ s: ZUPT off") == 1);
  std::smatch m;
  const std::string counts = "vehicle constraints: ([0-9]+) ZUPT updates in 2 standstills \\(([0-9]+) gated\\), "
                             "([0-9]+) NHC updates \\(0 gated\\), 0 failed updates";
  REQUIRE(std::regex_search(on, m, std::regex(counts)));
  CHECK(std::stol(m[1]) > 350);  // about 10 per second of the 30 + 10 s standing
  CHECK(std::stol(m[3]) > 80);   // 2 per second while driving straight above 1 m/s

  std::string off;
  REQUIRE(run("off", "", off) == 0);
  CHECK(count(off, "vehicle constraints") == 0);
  CHECK(count(off, "standstill") == 0);

  std::string bad;
  CHECK(run("bad", "nhc: true, mounting_rotation: [0, 1 deg]", bad) != 0);
  CHECK_THAT(bad, Contains("'mounting_rotation' needs 3 values"));
}
