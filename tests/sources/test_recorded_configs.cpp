// configs/recorded/: the pipelines a user copies build with their data's paths
// and run end to end on the shipped sample recordings.
#include <catch2/catch.hpp>

#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {
const fs::path kRecorded = fs::path(IMANAV_SOURCE_DIR) / "configs" / "recorded";
const fs::path kSamples = fs::path(IMANAV_SOURCE_DIR) / "tests" / "data" / "replay";
}  // namespace

TEST_CASE("configs/recorded: the KF-GINS pipeline runs on a KF-GINS sample and writes navresult.nav", "[recorded]") {
  const fs::path out = freshDir("recorded_kfgins");
  const std::vector<std::string> sets = {
      "nodes.replay.params.path=" + (kSamples / "kfgins_imu.txt").string(),
      "nodes.replay.params.gnss_path=" + (kSamples / "kfgins_gnss_vel.txt").string(),
      "nodes.replay.params.kfgins_imu_rate_hz=200",
      "vars.sow=456300",
      // The 0.2 s sample is too short to align on: the state is given.
      "nodes.ins.params.initialization=config",
      "nodes.ins.params.initial_latitude=30.4447858054 deg",
      "nodes.ins.params.initial_longitude=114.4718661162 deg",
      "nodes.ins.params.initial_height=21.095 m",
      "nodes.ins.params.initial_attitude=[0, 0, 63.4 deg]"};
  const GraphSpec spec = loadGraphSpec((kRecorded / "kfgins.yaml").string(), sets);
  auto graph = Graph::build(spec, builtinPlugins(), BuildOptions{out.string(), "warn"});
  makeExecutor(spec.executor)->run(*graph);
  // 40 IMU samples: the first primes the mechanization, each later one is a solution.
  CHECK(lineCount(out / "navresult.nav") == 39);
  CHECK(lineCount(out / "ins.csv") == 1 + 39);
}

TEST_CASE("configs/recorded: the CSV + RTKLIB pipeline builds on a user CSV and a .pos file", "[recorded]") {
  const fs::path out = freshDir("recorded_csv");
  const std::vector<std::string> sets = {"nodes.replay.params.path=" + (kSamples / "imu_wide.yaml").string(),
                                         "nodes.replay.params.gnss_path=" + (kSamples / "rtklib_llh_week.pos").string()};
  const GraphSpec spec = loadGraphSpec((kRecorded / "csv_rtklib.yaml").string(), sets);
  CHECK_NOTHROW(Graph::build(spec, builtinPlugins(), BuildOptions{out.string(), "warn"}));
}
