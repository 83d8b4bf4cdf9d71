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

TEST_CASE("configs/recorded: IMU and GNSS files on different time bases are refused at the start", "[recorded]") {
  // The mutation probe's case: time_offset_s of the IMU options changed, so
  // the IMU samples start 1e8 s after the fixes; the alignment then waited
  // for a fix among the IMU samples and the run ended "alignment never
  // completed", without saying where.
  const fs::path dir = freshDir("recorded_time_bases");
  for (const char* f : {"imu_wide.csv", "rtklib_llh_week.pos"}) fs::copy_file(kSamples / f, dir / f);
  std::string options = readFile(kSamples / "imu_wide.yaml");
  const std::string offset = "time_offset_s: -1.0";
  REQUIRE(options.find(offset) != std::string::npos);
  writeFile(dir / "imu.yaml", options.replace(options.find(offset), offset.size(), "time_offset_s: 100000000"));
  const std::string run = "run " + (kRecorded / "csv_rtklib.yaml").string() + " --out " + (dir / "out").string() +
                          " --set nodes.replay.params.path=" + (dir / "imu.yaml").string() +
                          " --set nodes.replay.params.gnss_path=" + (dir / "rtklib_llh_week.pos").string();
  std::string output;
  CHECK(runImanav(run, &output) != 0);
  CHECK_THAT(output, Catch::Contains("node 'replay': the first IMU sample is at 1e+08 s and the first GNSS fix at 0 s") &&
                         Catch::Contains("more than max_start_offset 86400 s") &&
                         Catch::Contains("different time bases"));
  // Without the check the same files go further (and are refused later, differently).
  CHECK(runImanav(run + " --set nodes.replay.params.max_start_offset=0", &output) != 0);
  CHECK_THAT(output, !Catch::Contains("different time bases"));
}
