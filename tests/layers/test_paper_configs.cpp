// The fusion node plugins in the paper comparison graphs (configs/paper/),
// run through the imanav binary on a short stretch of the paper flight.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;
using imanav::test::freshDir;
using imanav::test::readFile;

const char* const kPipelines[] = {"gps_only",   "single_imu_gps",       "single_imu_inertial", "ima_uncompensated",
                                  "three_layer", "three_layer_faithful", "virtual_imu"};

std::string config(const std::string& name) { return std::string(IMANAV_SOURCE_DIR) + "/configs/paper/" + name; }

// Runs `imanav run CONFIG --out OUT ARGS` over `seconds` of flight; returns summary.json.
std::string run(const std::string& cfg, const fs::path& out, const std::string& args, double seconds = 60.0) {
  const fs::path log = out.string() + ".log";
  const std::string cmd = std::string(IMANAV_BINARY_DIR) + "/bin/imanav run " + config(cfg) + " --out " + out.string() +
                          " --set vars.duration=" + std::to_string(seconds) +
                          " --set nodes.metrics.params.series=false " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  INFO(readFile(log));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  REQUIRE(fs::exists(out / "summary.json"));
  return readFile(out / "summary.json");
}

// `field` of pipeline `name` in summary.json; NaN when absent or null.
double value(const std::string& json, const std::string& name, const std::string& field) {
  const std::regex block("\"" + name + "\": \\{([^}]*)\\}");
  std::smatch m;
  if (!std::regex_search(json, m, block)) return std::nan("");
  const std::string body = m[1];
  const std::regex number("\"" + field + "\": ([-+0-9.eE]+)");
  std::smatch n;
  if (!std::regex_search(body, n, number)) return std::nan("");
  return std::stod(n[1]);
}

}  // namespace

TEST_CASE("compare.yaml runs every pipeline with finite errors", "[layers]") {
  const fs::path out = freshDir("compare");
  const std::string json = run("compare.yaml", out / "run", "");
  for (const char* p : kPipelines) {
    INFO(p << "\n" << json);
    CHECK(std::isfinite(value(json, p, "velocity_rmse")));
    CHECK(std::isfinite(value(json, p, "horizontal_rmse")));
    CHECK(value(json, p, "samples") > 0);
  }
  // The GPS-aided IMA beats GPS alone (docs/fusion.md: ~4x in velocity).
  INFO(json);
  CHECK(value(json, "three_layer", "velocity_rmse") < 0.5 * value(json, "gps_only", "velocity_rmse"));
  CHECK(value(json, "three_layer", "horizontal_rmse") < value(json, "gps_only", "horizontal_rmse"));
}

TEST_CASE("each single-pipeline file runs alone", "[layers]") {
  const fs::path out = freshDir("single");
  for (const char* p : kPipelines) {
    INFO(p);
    const std::string json = run(std::string(p) + ".yaml", out / p, "", 20.0);
    CHECK(std::isfinite(value(json, p, "velocity_rmse")));
  }
}

TEST_CASE("every shipped paper and bench graph validates", "[layers]") {
  for (const char* f : {"paper/outages.yaml", "paper/three_layer_dds.yaml", "bench/latency.yaml", "bench/latency_dds.yaml",
                        "paper/three_layer_engine.yaml", "paper/ima_uncompensated.yaml", "paper/single_imu_inertial.yaml"}) {
    INFO(f);
    const std::string log = (fs::temp_directory_path() / "imanav-validate.log").string();
    const std::string cmd = std::string(IMANAV_BINARY_DIR) + "/bin/imanav validate " + IMANAV_SOURCE_DIR + "/configs/" + f +
                            " > " + log + " 2>&1";
    const int status = std::system(cmd.c_str());
    INFO(readFile(log));
    CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  }
}

TEST_CASE("three_layer with ukf, ekf, ckf, srukf gives the same accuracy", "[layers]") {
  // Stated tolerance: 2 % relative (the engine's test_filter_kinds finds the
  // estimators equivalent on this linear-measurement problem).
  constexpr double kTolerance = 0.02;
  const fs::path out = freshDir("swap");
  const auto every = [](const std::string& f) {
    return "--set nodes.three_layer.params.filter=" + f + " --set 'nodes.local_{i+1}.params.filter=" + f + "'";
  };
  const std::string ref = run("three_layer.yaml", out / "ukf", every("ukf"));
  const double v0 = value(ref, "three_layer", "velocity_rmse"), h0 = value(ref, "three_layer", "horizontal_rmse");
  REQUIRE(std::isfinite(v0));
  for (const char* f : {"ekf", "ckf", "srukf"}) {
    const std::string json = run("three_layer.yaml", out / f, every(f));
    INFO(f << ": " << json << "\nukf: " << ref);
    CHECK(value(json, "three_layer", "velocity_rmse") == Approx(v0).epsilon(kTolerance));
    CHECK(value(json, "three_layer", "horizontal_rmse") == Approx(h0).epsilon(kTolerance));
  }
}

TEST_CASE("deterministic and threaded executors give identical summaries", "[layers]") {
  const fs::path out = freshDir("exec");
  const std::string det = run("compare.yaml", out / "det", "--set executor.type=deterministic", 20.0);
  const std::string thr = run("compare.yaml", out / "thr", "--set executor.type=threaded", 20.0);
  CHECK(det == thr);
}

TEST_CASE("three_layer reports IMU exclusions and flags degraded solutions", "[layers]") {
  const fs::path out = freshDir("fault");
  // Zero relative-error thresholds: the median test excludes IMUs one by one
  // down to fault_min_included (2). The layered graph's layer-2 node and the
  // single-node engine decide alike.
  for (const auto& [config, node] : {std::pair{"three_layer.yaml", "ima"}, std::pair{"three_layer_engine.yaml", "three_layer"}}) {
    INFO(config);
    const std::string p = std::string(" --set nodes.") + node + ".params.";
    const std::string json = run(config, out / node,
                                 p + "fault_attitude_threshold=0" + p + "fault_velocity_threshold=0" + p +
                                     "fault_position_threshold=0" + p + "fault_spread_factor=0",
                                 10.0);
    const std::string log = readFile(out.string() + "/" + node + ".log");
    INFO(log);
    CHECK(log.find("IMU 0 excluded (relative_error_threshold)") != std::string::npos);
    CHECK(log.find("IMU 3 excluded") == std::string::npos);
    CHECK(value(json, "three_layer", "degraded") > 0);
  }
  const std::string clean = run("three_layer.yaml", out / "clean", "", 10.0);
  CHECK(value(clean, "three_layer", "degraded") == 0);
}

TEST_CASE("three_layer reports gated GNSS fixes", "[layers]") {
  const fs::path out = freshDir("gate");
  // A 50 % gate rejects about half of the consistent fixes.
  run("three_layer.yaml", out / "run", "--set nodes.three_layer.params.gnss_gate_probability=0.5", 10.0);
  const std::string log = readFile(out.string() + "/run.log");
  INFO(log);
  CHECK(log.find("GNSS fix gated: NIS") != std::string::npos);
  CHECK(log.find("GNSS accepted 0") == std::string::npos);
}

namespace {

// Counts of the GNSS flags in a nav_writer CSV (column `flags`).
struct FlagCounts {
  int aided = 0, rejected = 0, reopened = 0, before_armed = 0;
  double first_rejected_s = -1.0;
};

FlagCounts flagCounts(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  FlagCounts c;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    REQUIRE(f.size() == 16);
    const unsigned long flags = std::stoul(f[14]);
    if (flags & (1u << 3)) ++c.aided;
    if (flags & (1u << 8)) ++c.reopened;
    if (flags & (1u << 9)) ++c.before_armed;
    if (flags & (1u << 4)) {
      ++c.rejected;
      if (c.first_rejected_s < 0) c.first_rejected_s = std::stod(f[0]);
    }
  }
  return c;
}

// "GNSS gate: A fixes accepted, G gated, R re-openings, B above the gate ..." of a node's log.
std::vector<long> gateLog(const std::string& log, const std::string& node) {
  const std::regex line("\\[" + node + "\\][^\\n]*GNSS gate: ([0-9]+) fixes accepted, ([0-9]+) gated, ([0-9]+) re-openings, ([0-9]+) above");
  std::smatch m;
  if (!std::regex_search(log, m, line)) return {};
  return {std::stol(m[1]), std::stol(m[2]), std::stol(m[3]), std::stol(m[4])};
}

}  // namespace

TEST_CASE("summary.json's GNSS counts equal the flags of the written solutions and the node's log", "[layers][gate]") {
  const fs::path out = freshDir("gate-counts");
  // A 50 % gate armed after 5 fixes, scaled raises: fixes above the unarmed
  // gate, gated fixes and re-openings in one minute of flight.
  for (const auto& [cfg, node] : {std::pair{"single_imu_gps.yaml", "single_imu_gps"}, std::pair{"virtual_imu.yaml", "virtual_imu"},
                                  std::pair{"three_layer.yaml", "three_layer"}}) {
    int rejected = 0, before_armed = 0;
    for (const int seed : {1, 2, 3}) {
      INFO(cfg << " seed " << seed);
      const std::string p = std::string(" --set nodes.") + node + ".params.";
      const fs::path dir = out / (std::string(node) + "-" + std::to_string(seed));
      const std::string json =
          run(cfg, dir,
              "--set vars.seed=" + std::to_string(seed) + p + "gnss_gate_probability=0.5" + p +
                  "gnss_gate_after_fixes=5" + p + "gnss_gate_inflation=scale",
              60.0);
      INFO(json);
      const FlagCounts c = flagCounts(dir / (std::string(node) + ".csv"));
      rejected += c.rejected;
      before_armed += c.before_armed;
      CHECK(value(json, node, "gnss_aided") == c.aided);
      CHECK(value(json, node, "gnss_rejected") == c.rejected);
      CHECK(value(json, node, "gnss_reopened") == c.reopened);
      CHECK(value(json, node, "gnss_before_armed") == c.before_armed);
      CHECK(value(json, node, "gnss_first_rejected_s") == Approx(c.first_rejected_s).margin(1e-9));
      const std::string log = readFile(dir.string() + ".log");
      INFO(log);
      const std::vector<long> counted = gateLog(log, node);
      REQUIRE(counted.size() == 4);
      CHECK(counted[0] == c.aided);
      CHECK(counted[1] == c.rejected);
      CHECK(counted[2] == c.reopened);
      CHECK(counted[3] == c.before_armed);
    }
    // The decisions the counts are about did happen.
    CHECK(rejected > 0);
    CHECK(before_armed > 0);
  }
}
