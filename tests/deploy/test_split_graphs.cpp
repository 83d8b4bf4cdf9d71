// Graphs split over processes with `process:` keys and run by `imanav
// launch` over Cyclone DDS on loopback deliver to every node exactly what
// the single-process run delivers (docs/distributed.md).
#include "deploy_fixtures.hpp"

using namespace imanav::test;

namespace {

// The runtime tests' order-sensitive diamond (tests/runtime/test_executors.cpp)
// with a loop through feedback inputs, spread over four processes: any
// difference in delivery order changes the recorded numbers.
std::string splitGraph() {
  return std::string("graph: split-diamond\nplugin_paths: [") + IMANAV_BINARY_DIR + R"(/tests/plugins]
vars: {imus: 3}
executor: {type: threaded, queue_capacity: 8}
nodes:
  src: {plugin: test_ticker, process: source, params: {channels: "${imus}", count: 400, gnss_every: 7, seed: 3}}
  a_{i}: {plugin: test_mixer, count: "${imus}", process: "mix_{i}", params: {gain: 0.7}}
  join: {plugin: test_mixer, params: {gain: 0.95}}
  rec: {plugin: test_recorder}
connections:
  - src.imu[{i}] -> a_{i}.imu
  - src.gnss -> a_{i}.gnss
  - a_{i}.nav -> join.nav
  - src.gnss -> join.gnss
  - src.imu -> join.imu
  - join.nav -> a_{i}.feedback
  - join.nav -> rec.nav
  - a_{i}.nav -> rec.nav
)";
}

}  // namespace

TEST_CASE("a graph split over five processes records what one process records", "[deploy]") {
  const auto dir = freshDir("split");
  const std::string graph = writeFile(dir / "g.yaml", splitGraph());
  REQUIRE(runImanav("run " + graph + " --out " + (dir / "one").string(), dir / "one.log") == 0);
  const std::string reference = readFile(dir / "one" / "rec.txt");
  REQUIRE(reference.size() > 1000);
  const int rc = runImanav("launch " + graph + " --out " + (dir / "dds").string(), dir / "launch.log");
  INFO(readFile(dir / "launch.log") << allLogs(dir / "dds"));
  REQUIRE(rc == 0);
  CHECK(readFile(dir / "dds" / "rec.txt") == reference);
  CHECK(readFile(dir / "launch.log").find("5 processes") != std::string::npos);
  // Queues of two messages: the source runs ahead, so the DDS readers find
  // queues full and hold their samples back (the writers wait) until the
  // consumers take, or let a queue grow while its consumer waits for
  // another input.
  const int small = runImanav("launch " + graph + " --out " + (dir / "small").string() +
                                  " --set executor.queue_capacity=2 --log-level debug",
                              dir / "small.log");
  INFO(readFile(dir / "small.log") << allLogs(dir / "small"));
  REQUIRE(small == 0);
  CHECK(readFile(dir / "small" / "rec.txt") == reference);
}

TEST_CASE("the DDS-deployed paper pipeline writes the in-process summary.json", "[deploy]") {
  const auto dir = freshDir("paper");
  const std::string graph = std::string(IMANAV_SOURCE_DIR) + "/configs/paper/three_layer_dds.yaml";
  const std::string sets = " --set vars.duration=10 --set nodes.metrics.params.series=false";
  REQUIRE(runImanav("run " + graph + " --out " + (dir / "one").string() + sets, dir / "one.log") == 0);
  const int rc = runImanav("launch " + graph + " --out " + (dir / "dds").string() + sets, dir / "launch.log");
  INFO(readFile(dir / "launch.log") << allLogs(dir / "dds"));
  REQUIRE(rc == 0);
  const std::string one = readFile(dir / "one" / "summary.json");
  REQUIRE(one.find("\"three_layer\"") != std::string::npos);
  CHECK(readFile(dir / "dds" / "summary.json") == one);
  // Every local filter ran in its own process.
  for (int s = 1; s <= 4; ++s) CHECK(fs::exists(dir / "dds" / "logs" / ("lf_" + std::to_string(s) + ".log")));
}

TEST_CASE("16 IMUs, four local filters per process on two threads, write the deterministic summary.json", "[deploy]") {
  const auto dir = freshDir("paper16");
  const std::string graph = std::string(IMANAV_SOURCE_DIR) + "/configs/paper/three_layer_dds.yaml";
  const std::string sets = " --set vars.imus=16 --set vars.duration=5 --set nodes.metrics.params.series=false";
  REQUIRE(runImanav("run " + graph + " --out " + (dir / "one").string() + sets + " --set executor.type=deterministic",
                    dir / "one.log") == 0);
  const std::string one = readFile(dir / "one" / "summary.json");
  REQUIRE(one.find("\"three_layer\"") != std::string::npos);
  // In one process, the local filters spread over two threads.
  REQUIRE(runImanav("run " + graph + " --out " + (dir / "threads").string() + sets +
                        " --set nodes.local_{i+1}.thread=lf_{i%2}",
                    dir / "threads.log") == 0);
  CHECK(readFile(dir / "threads" / "summary.json") == one);
  const int rc = runImanav("launch " + graph + " --out " + (dir / "dds").string() + sets +
                               " --set nodes.local_{i+1}.process=lf_{i%4} --set nodes.local_{i+1}.thread=t_{i%2}",
                           dir / "launch.log");
  INFO(readFile(dir / "launch.log") << allLogs(dir / "dds"));
  REQUIRE(rc == 0);
  CHECK(readFile(dir / "launch.log").find("5 processes") != std::string::npos);
  CHECK(readFile(dir / "dds" / "summary.json") == one);
}

TEST_CASE("a QoS mismatch between the two ends of a link is reported clearly", "[deploy]") {
  const auto dir = freshDir("qos");
  const std::string head = std::string("graph: qos-mismatch\nplugin_paths: [") + IMANAV_BINARY_DIR + R"(/tests/plugins]
executor: {type: threaded}
nodes:
  src: {plugin: test_ticker, process: source, params: {channels: 1, count: 200, seed: 1}}
  m: {plugin: test_mixer}
  rec: {plugin: test_recorder}
connections:
  - m.nav -> rec.nav
)";
  // The same graph with two readings of the link's QoS: each process reads its own file.
  const std::string writer = writeFile(dir / "w.yaml", head + "  - {from: \"src.imu[0]\", to: m.imu, qos: realtime}\n");
  const std::string reader = writeFile(dir / "r.yaml", head + "  - {from: \"src.imu[0]\", to: m.imu, qos: replay}\n");
  const std::string domain = "IMANAV_DDS_DOMAIN=" + std::to_string(testDomain());
  const std::string cmd = domain + " timeout -k 5 60 " + imanavBinary() + " run " + writer + " --process source --out " +
                          (dir / "w").string() + " > " + (dir / "w.log").string() + " 2>&1 & " + domain +
                          " timeout -k 5 60 " + imanavBinary() + " run " + reader + " --process main --out " + (dir / "r").string() + " > " +
                          (dir / "r.log").string() + " 2>&1; wait";
  std::system(cmd.c_str());
  const std::string logs = readFile(dir / "w.log") + readFile(dir / "r.log");
  INFO(logs);
  CHECK(logs.find("QoS mismatch") != std::string::npos);
  CHECK(logs.find("reliab") != std::string::npos);  // names the policy
}
