// Faults of a split graph: a killed local-filter process leaves layers 2 and
// 3 running on the other IMUs (degraded output), and, restarted by the
// launcher, it rejoins (docs/distributed.md).
#include <signal.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <regex>
#include <thread>

#include "deploy_fixtures.hpp"

using namespace imanav::test;

namespace {

// pid of `process` in DIR/launch.json, or -1.
int pidOf(const fs::path& dir, const std::string& process) {
  const std::string json = readFile(dir / "launch.json");
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + process + "\": (-?[0-9]+)"))) return -1;
  return std::stoi(m[1]);
}

double field(const std::string& json, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(json, m, std::regex("\"" + name + "\": ([-+0-9.eE]+)"))) return std::nan("");
  return std::stod(m[1]);
}

}  // namespace

TEST_CASE("a killed local filter degrades the fusion, and restarted it rejoins", "[deploy][faults]") {
  const auto dir = freshDir("kill");
  const auto out = dir / "dds";
  const std::string graph = std::string(IMANAV_SOURCE_DIR) + "/configs/paper/three_layer_dds.yaml";
  // Paced at 4x real time: 40 s of flight take about 10 s, time to kill lf_2.
  const std::string cmd = "IMANAV_DDS_DOMAIN=" + std::to_string(testDomain()) + " timeout -k 5 120 " + imanavBinary() +
                          " launch " + graph + " --out " + out.string() +
                          " --restart 1 --set vars.duration=40 --set executor.realtime=true --set executor.speed=4"
                          " --set nodes.metrics.params.series=false > " + (dir / "launch.log").string() + " 2>&1 &";
  REQUIRE(std::system(cmd.c_str()) == 0);
  int victim = -1;
  for (int k = 0; k < 200 && victim <= 0; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    victim = pidOf(out, "lf_2");
  }
  REQUIRE(victim > 0);
  // While the array runs (200 solutions out), with time left to rejoin.
  REQUIRE(waitForRows(out / "three_layer.csv", 200));
  REQUIRE(::kill(victim, SIGKILL) == 0);
  // The launcher restarts it; wait for the whole run to end.
  for (int k = 0; k < 1200; ++k) {
    if (readFile(dir / "launch.log").find("paper position") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const std::string launch = readFile(dir / "launch.log");
  const std::string main_log = readFile(out / "logs" / "main.log");
  INFO(launch << allLogs(out));
  CHECK(launch.find("lf_2 (pid " + std::to_string(victim) + "): killed by signal 9") != std::string::npos);
  CHECK(launch.find("lf_2 restarted") != std::string::npos);
  CHECK(main_log.find("IMU 2 leaves the array") != std::string::npos);
  CHECK(main_log.find("IMU 2 rejoins the array") != std::string::npos);
  const std::string summary = readFile(out / "summary.json");
  REQUIRE(!summary.empty());
  // Solutions kept coming; some of them were made without IMU 2.
  CHECK(field(summary, "samples") > 3500);
  CHECK(field(summary, "degraded") > 0);
  CHECK(field(summary, "degraded") < field(summary, "samples"));
  CHECK(field(summary, "velocity_rmse") < 0.5);
}

TEST_CASE("Ctrl-C on the launcher stops every process cleanly, files complete", "[deploy][faults]") {
  const auto dir = freshDir("sigint");
  const auto out = dir / "dds";
  const std::string graph = std::string(IMANAV_SOURCE_DIR) + "/configs/paper/three_layer_dds.yaml";
  // The launcher runs directly in the background (its pid is what gets the
  // signal); the test bounds the wait itself.
  const std::string cmd = "IMANAV_DDS_DOMAIN=" + std::to_string(testDomain()) + " " + imanavBinary() + " launch " + graph +
                          " --out " + out.string() +
                          " --set vars.duration=60 --set executor.realtime=true --set executor.speed=4"
                          " --set nodes.metrics.params.series=false > " + (dir / "launch.log").string() +
                          " 2>&1 & echo $! > " + (dir / "pid").string();
  REQUIRE(std::system(cmd.c_str()) == 0);
  const int pid = std::stoi(readFile(dir / "pid"));
  for (int k = 0; k < 200 && pidOf(out, "lf_4") <= 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // Mid-run: once 200 solutions are out.
  REQUIRE(waitForRows(out / "three_layer.csv", 200));
  REQUIRE(::kill(pid, SIGINT) == 0);
  bool ended = false;
  for (int k = 0; k < 600 && !ended; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ended = readFile(dir / "launch.log").find("paper position") != std::string::npos;
  }
  if (!ended) ::kill(pid, SIGKILL);
  CHECK(ended);
  const std::string launch = readFile(dir / "launch.log");
  INFO(launch << allLogs(out));
  CHECK(launch.find("stopping every process") != std::string::npos);
  for (const char* p : {"main", "lf_1", "lf_2", "lf_3", "lf_4"}) {
    CHECK(launch.find(std::string(p) + " (pid") != std::string::npos);  // its exit is reported
  }
  // What was written is complete: the summary, and the CSV ends with a full line.
  const std::string summary = readFile(out / "summary.json");
  CHECK(field(summary, "samples") > 100);
  CHECK(field(summary, "samples") < 6000);  // stopped early
  const std::string csv = readFile(out / "three_layer.csv");
  REQUIRE(!csv.empty());
  CHECK(csv.back() == '\n');
}
