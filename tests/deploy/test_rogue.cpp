// A rogue participant on the topics of a split graph: random bytes of the
// right type under foreign writer ids, and a writer of another message type
// on a topic. Both are refused and counted by the readers, and the run
// writes the summary.json of the run without them (docs/reliability.md).
#include <signal.h>

#include <cstdio>
#include <regex>
#include <string>

#include "deploy_fixtures.hpp"

using namespace imanav::test;

namespace {

// Starts `command` in the background; returns its pid.
int startInBackground(const std::string& command) {
  FILE* p = ::popen((command + " & echo $!").c_str(), "r");
  REQUIRE(p != nullptr);
  int pid = -1;
  REQUIRE(std::fscanf(p, "%d", &pid) == 1);
  ::pclose(p);
  return pid;
}

// The count in "... N samples refused" of a process log, or -1.
long refusedIn(const std::string& log) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("producers lost, ([0-9]+) samples refused"))) return -1;
  return std::stol(m[1]);
}

}  // namespace

TEST_CASE("a rogue participant's samples are refused and counted, the run unchanged", "[deploy][faults]") {
  const auto dir = freshDir("rogue");
  const std::string graph = std::string(IMANAV_SOURCE_DIR) + "/configs/paper/three_layer_dds.yaml";
  const std::string sets = " --set vars.duration=10 --set nodes.metrics.params.series=false";
  REQUIRE(runImanav("run " + graph + " --out " + (dir / "one").string() + sets, dir / "one.log") == 0);

  const std::string env = "IMANAV_DDS_DOMAIN=" + std::to_string(testDomain()) + " ";
  const std::string rogue = env + "timeout -k 2 200 " + IMANAV_DDS_ROGUE;
  // The truth stream is read by the four local-filter processes (their
  // `init`; each IMU channel has a topic of its own), local_1 by main.
  const int garbage = startInBackground(rogue + " --topic imanav/paper_three_layer_dds/sim/truth --type nav" +
                                        " --mode garbage --rate 500 --seconds 180 --seed 7 > " +
                                        (dir / "garbage.log").string() + " 2>&1");
  const int wrong = startInBackground(rogue + " --topic imanav/paper_three_layer_dds/local_1/local --type error_state" +
                                      " --mode wrong-type --rate 100 --seconds 180 > " + (dir / "wrong.log").string() +
                                      " 2>&1");
  const int rc = runImanav("launch " + graph + " --out " + (dir / "dds").string() + sets, dir / "launch.log");
  ::kill(garbage, SIGTERM);
  ::kill(wrong, SIGTERM);
  INFO(readFile(dir / "launch.log") << allLogs(dir / "dds") << readFile(dir / "garbage.log") << readFile(dir / "wrong.log"));
  REQUIRE(rc == 0);
  CHECK(readFile(dir / "dds" / "summary.json") == readFile(dir / "one" / "summary.json"));
  // Every reader of the truth stream refused garbage, and said so.
  for (int s = 1; s <= 4; ++s) {
    const std::string log = readFile(dir / "dds" / "logs" / ("lf_" + std::to_string(s) + ".log"));
    CHECK(refusedIn(log) > 0);
    CHECK(log.find("sample refused (refused: a sample of writer") != std::string::npos);
  }
  const std::string main_log = readFile(dir / "dds" / "logs" / "main.log");
  CHECK(refusedIn(main_log) > 0);
  CHECK(main_log.find("a writer carries another message type on this topic") != std::string::npos);
}
