#include <catch2/catch.hpp>

#include "imanav/base/config_error.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

const fs::path kReplay = fs::path(IMANAV_SOURCE_DIR) / "tests/data/replay";

// Strapdown of IMU 0 raw and IMU 1 calibrated, initialised from truth,
// all written by nav_writer; `source` is the node definition of `src`.
std::string pipeline(const std::string& source, const std::string& extra_nodes = "",
                     const std::string& extra_connections = "") {
  return "graph: pipe\nnodes:\n  src: " + source + "\n" +
         "  raw_0: {plugin: strapdown, params: {imu_index: 0}}\n"
         "  cal_1: {plugin: strapdown, params: {imu_index: 1, calibration: \"builtin:calibration/paper-table1.yaml\"}}\n"
         "  out: {plugin: nav_writer}\n" + extra_nodes +
         "connections:\n"
         "  - src.imu[0] -> raw_0.imu\n  - src.imu[1] -> cal_1.imu\n"
         "  - src.truth -> raw_0.init\n  - src.truth -> cal_1.init\n"
         "  - src.truth -> out.nav\n  - raw_0.nav -> out.nav\n  - cal_1.nav -> out.nav\n" + extra_connections;
}

const char* kSaver = "  save: {plugin: dataset_writer, params: {dir: saved}}\n";
const char* kSaverConnections =
    "  - src.imu -> save.imu\n  - src.gnss -> save.gnss\n  - src.truth_imu -> save.truth_imu\n  - src.truth -> save.truth\n";

std::string replayNode(const fs::path& dataset) {
  return "{plugin: csv_replay, params: {format: dataset, path: \"" + dataset.string() + "\"}}";
}

}  // namespace

TEST_CASE("replay: a saved simulation replays into bit-identical results", "[replay]") {
  const auto a = freshDir("sim"), b = freshDir("replay"), c = freshDir("resave");
  runGraph(a, pipeline("{plugin: sim_ima, params: {imu_count: 3, duration: 30, seed: 4, gnss_rate_hz: 2}}", kSaver,
                       kSaverConnections),
           a);
  runGraph(b, pipeline(replayNode(a / "saved"), kSaver, kSaverConnections), b);
  for (const char* f : {"truth.csv", "raw_0.csv", "cal_1.csv"}) {
    INFO(f);
    REQUIRE(lineCount(a / f) == 1 + 3001);
    CHECK(readFile(a / f) == readFile(b / f));
  }
  // Saving the replay again reproduces the dataset byte for byte.
  for (const char* f : {"imu_0.csv", "imu_1.csv", "imu_2.csv", "gnss.csv", "truth.csv", "meta.yaml"}) {
    INFO(f);
    CHECK(readFile(a / "saved" / f) == readFile(b / "saved" / f));
  }
  CHECK(lineCount(a / "saved/gnss.csv") == 1 + 61);
  // ... and the comparison can fail: another seed gives other results.
  runGraph(c, pipeline("{plugin: sim_ima, params: {imu_count: 3, duration: 30, seed: 5, gnss_rate_hz: 2}}"), c);
  CHECK(readFile(a / "raw_0.csv") != readFile(c / "raw_0.csv"));
  CHECK(readFile(a / "truth.csv") == readFile(c / "truth.csv"));
}

TEST_CASE("replay: nav_writer columns", "[replay][nav_writer]") {
  const auto a = freshDir("cols");
  runGraph(a, pipeline("{plugin: sim_ima, params: {imu_count: 2, duration: 1}}"), a);
  const std::string text = readFile(a / "truth.csv");
  CHECK(text.rfind("t_s,lat_rad,lon_rad,h_m,vE,vN,vU,roll_rad,pitch_rad,yaw_rad,qw,qx,qy,qz,flags,imus_used\n", 0) == 0);
  const auto rows = readCsv(a / "truth.csv");
  REQUIRE(rows.size() == 101);
  CHECK(rows[0][0] == 0.0);
  CHECK(rows[0][1] == Approx(31.29 * M_PI / 180));
  CHECK(rows[0][9] == Approx(60 * M_PI / 180));  // yaw
  CHECK(rows[0][14] == (kNavTruth | kNavHasAttitude));
  const auto sd = readCsv(a / "raw_0.csv");
  CHECK(sd[5][14] == static_cast<double>(kNavHasAttitude));
  CHECK(sd[5][15] == 1);
  CHECK(text.find("0.010000000,") != std::string::npos);
}

TEST_CASE("replay: the sample dataset rewrites to identical CSV files", "[replay][csv_replay]") {
  const auto d = freshDir("sample");
  runGraph(d, "graph: s\nnodes:\n  src: " + replayNode(kReplay / "dataset") + "\n" + kSaver + "connections:\n" + kSaverConnections, d);
  for (const char* f : {"imu_0.csv", "imu_1.csv", "gnss.csv", "truth.csv"}) {
    INFO(f);
    CHECK(readFile(d / "saved" / f) == readFile(kReplay / "dataset" / f));
  }
  const std::string meta = readFile(d / "saved/meta.yaml");
  CHECK(meta.find("imu_count: 2") != std::string::npos);
  CHECK(meta.find("gnss_rate_hz: 10") != std::string::npos);
}

TEST_CASE("replay: IMU CSV with options, KF-GINS and RTKLIB sample files", "[replay][csv_replay]") {
  const auto d = freshDir("formats");
  auto replay = [&](const std::string& name, const std::string& params) {
    const auto out = d / name;
    fs::create_directories(out);
    runGraph(out, "graph: f\nnodes:\n  src: {plugin: csv_replay, params: {" + params + "}}\n" + kSaver +
                      "connections:\n  - src.imu -> save.imu\n  - src.gnss -> save.gnss\n", out);
    return out / "saved";
  };
  const std::string r = kReplay.string() + "/";
  const auto wide = replay("wide", "format: imu_csv, path: \"" + r + "imu_wide.yaml\", gnss_path: \"" + r + "rtklib_llh_week.pos\"");
  CHECK(lineCount(wide / "imu_0.csv") == 1 + 30);
  CHECK(lineCount(wide / "imu_1.csv") == 1 + 30);
  const auto imu = readCsv(wide / "imu_0.csv");
  CHECK(imu[0][1] == Approx(0.5 * M_PI / 180));
  CHECK(imu[0][6] == Approx(9.80665));
  CHECK(lineCount(wide / "gnss.csv") > 1);

  const auto kf = replay("kf", "format: kfgins, path: \"" + r + "kfgins_imu.txt\", gnss_path: \"" + r +
                                   "kfgins_gnss_vel.txt\", epoch_s: 456300, kfgins_imu_rate_hz: 200");
  CHECK(lineCount(kf / "imu_0.csv") == 1 + lineCount(kReplay / "kfgins_imu.txt"));
  CHECK(lineCount(kf / "gnss.csv") == 1 + lineCount(kReplay / "kfgins_gnss_vel.txt"));
  CHECK(readCsv(kf / "gnss.csv")[0][0] == 0.0);
  CHECK(readCsv(kf / "imu_0.csv")[0][0] == 0.0);
  // Without imudatarate the rate comes from the data: the first sample only
  // starts the increments, every later one is the same.
  const auto from_data = replay("kf_rate", "format: kfgins, path: \"" + r + "kfgins_imu.txt\", epoch_s: 456300");
  const auto all = readCsv(kf / "imu_0.csv"), later = readCsv(from_data / "imu_0.csv");
  REQUIRE(later.size() + 1 == all.size());
  CHECK(later[0] == all[1]);
  CHECK(later.back() == all.back());

  // A replay window: records before start_s skipped, the stream ends after end_s.
  const auto window = replay("kf_window", "format: kfgins, path: \"" + r + "kfgins_imu.txt\", epoch_s: 456300, "
                                          "kfgins_imu_rate_hz: 200, start_s: 0.05, end_s: 0.1");
  const auto cut = readCsv(window / "imu_0.csv");
  REQUIRE(cut.size() == 11);  // 0.050, 0.055, ..., 0.100 s
  CHECK(cut.front()[0] == Approx(0.05));
  CHECK(cut.back()[0] == Approx(0.1));
  CHECK(cut[3] == all[13]);

  const auto pos = replay("pos", "format: rtklib, path: \"" + r + "rtklib_llh_calendar_vel.pos\"");
  const auto fixes = readCsv(pos / "gnss.csv");
  REQUIRE(!fixes.empty());
  CHECK(fixes[0][0] == 0.0);
  CHECK(fixes[0][14] == 1.0);  // has_velocity
}

TEST_CASE("replay: bad data names the file and the line", "[replay][csv_replay]") {
  const auto d = freshDir("bad");
  fs::copy(kReplay / "dataset", d / "ds");
  std::string text = readFile(d / "ds/imu_1.csv");
  std::size_t pos = 0;
  for (int line = 0; line < 4; ++line) pos = text.find('\n', pos) + 1;  // start of line 5
  text.replace(pos + text.substr(pos).find(',') + 1, 1, "x");
  writeFile(d / "ds/imu_1.csv", text);
  const std::string graph = "graph: b\nnodes:\n  src: " + replayNode(d / "ds") + "\n" + kSaver + "connections:\n" + kSaverConnections;
  std::string what;
  try {
    runGraph(d, graph, d);
  } catch (const std::exception& e) {
    what = e.what();
  }
  INFO(what);
  CHECK(what.find((d / "ds/imu_1.csv").string() + ":5:") != std::string::npos);

  std::string output;
  const auto file = writeFile(d / "cli.yaml", graph);
  CHECK(runImanav("run " + file + " --out " + (d / "cli").string(), &output) == 1);
  CHECK(output.find("imu_1.csv:5:") != std::string::npos);

  const std::string missing = "graph: m\nnodes:\n  src: {plugin: csv_replay, params: {path: nowhere}}\n" +
                              std::string(kSaver) + "connections:\n  - src.imu -> save.imu\n";
  CHECK_THROWS_AS(runGraph(d, missing, d), ConfigError);
}
