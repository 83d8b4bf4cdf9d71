#include <catch2/catch.hpp>

#include <chrono>

#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

const char* kFiles[] = {"imu_0.csv", "imu_1.csv", "imu_2.csv", "gnss.csv", "truth.csv"};

fs::path sim(const std::string& name, const std::string& args, std::string* output = nullptr) {
  const auto out = freshDir(name) / "ds";
  std::string text;
  REQUIRE(runImanav("sim " + args + " --out " + out.string(), &text) == 0);
  if (output) *output = text;
  return out;
}

// meta.yaml without its description line.
std::string metaWithoutDescription(const fs::path& folder) {
  std::stringstream in(readFile(folder / "meta.yaml"));
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.rfind("description:", 0) != 0) out += line + "\n";
  }
  return out;
}

}  // namespace

TEST_CASE("imanav sim: dataset files with the right row counts and a summary", "[cmd_sim]") {
  std::string output;
  const auto ds = sim("rows", "--imus 3 --seed 5 --duration 10", &output);
  for (const char* f : kFiles) CHECK(fs::exists(ds / f));
  CHECK_FALSE(fs::exists(ds / "imu_3.csv"));
  CHECK(lineCount(ds / "imu_2.csv") == 1 + 1001);
  CHECK(lineCount(ds / "truth.csv") == 1 + 1001);
  CHECK(lineCount(ds / "gnss.csv") == 1 + 11);
  const std::string meta = readFile(ds / "meta.yaml");
  CHECK(meta.find("imu_count: 3") != std::string::npos);
  CHECK(meta.find("imu_rate_hz: 100") != std::string::npos);
  CHECK(meta.find("seed=5") != std::string::npos);
  CHECK(meta.find("paper-flight.yaml") != std::string::npos);
  CHECK(meta.find("paper-table1.yaml") != std::string::npos);
  CHECK(meta.find("sim_ima 1.0.0") != std::string::npos);
  INFO(output);
  CHECK(output.find("imanav sim: 3 IMUs x 1001 samples, 11 GNSS fixes, 1001 truth rows") != std::string::npos);
  CHECK(std::count(output.begin(), output.end(), '\n') == 1);
}

TEST_CASE("imanav sim: same seed gives identical files, another seed other data", "[cmd_sim]") {
  const auto a = sim("seed-a", "--imus 3 --seed 5 --duration 10");
  const auto b = sim("seed-b", "--imus 3 --seed 5 --duration 10");
  const auto c = sim("seed-c", "--imus 3 --seed 6 --duration 10");
  for (const char* f : kFiles) {
    INFO(f);
    CHECK(readFile(a / f) == readFile(b / f));
  }
  CHECK(readFile(a / "imu_0.csv") != readFile(c / "imu_0.csv"));
  CHECK(readFile(a / "gnss.csv") != readFile(c / "gnss.csv"));
  CHECK(readFile(a / "truth.csv") == readFile(c / "truth.csv"));
  CHECK(readFile(a / "meta.yaml") != readFile(c / "meta.yaml"));
}

TEST_CASE("imanav sim: options map to the graph, and imanav run of it gives the same files", "[cmd_sim]") {
  const auto motion = (fs::path(IMANAV_SOURCE_DIR) / "configs/motion/static.yaml").string();
  const auto a = sim("equiv", motion + " --imus 3 --seed 9 --duration 4 --gnss-rate 2 --no-errors");
  const auto run = freshDir("equiv-run");
  const std::string graph = (fs::path(IMANAV_SOURCE_DIR) / "configs/demo/sim-dataset.yaml").string();
  REQUIRE(runImanav("run " + graph + " --out " + run.string() + " --set nodes.sim.params.motion=" + motion +
                    " --set nodes.sim.params.imu_count=3 --set nodes.sim.params.seed=9 --set nodes.sim.params.duration=4"
                    " --set nodes.sim.params.gnss_rate_hz=2 --set nodes.sim.params.apply_errors=false") == 0);
  for (const char* f : kFiles) {
    INFO(f);
    CHECK(readFile(a / f) == readFile(run / "dataset" / f));
  }
  CHECK(metaWithoutDescription(a) == metaWithoutDescription(run / "dataset"));
  CHECK(lineCount(a / "gnss.csv") == 1 + 9);
  CHECK(readFile(a / "meta.yaml").find("calibration=none") != std::string::npos);
}

TEST_CASE("imanav sim: usage errors", "[cmd_sim]") {
  std::string output;
  CHECK(runImanav("sim /nonexistent/motion.yaml --out " + (freshDir("err") / "x").string(), &output) == 2);
  CHECK(output.find("/nonexistent/motion.yaml") != std::string::npos);
  CHECK(runImanav("sim --imus 0 --out " + (freshDir("err") / "y").string(), &output) == 2);
  CHECK(runImanav("sim --imus 2", &output) == 2);  // --out is required
}

TEST_CASE("demo: free-inertial.yaml runs in seconds and calibration helps", "[demo]") {
  const auto out = freshDir("demo");
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(runImanav("run " + (fs::path(IMANAV_SOURCE_DIR) / "configs/demo/free-inertial.yaml").string() + " --out " +
                    out.string()) == 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const char* f : {"truth.csv", "raw_0.csv", "calibrated_0.csv"}) CHECK(lineCount(out / f) == 1 + 60001);
  const auto truth = readCsv(out / "truth.csv"), raw = readCsv(out / "raw_0.csv"), cal = readCsv(out / "calibrated_0.csv");
  auto horizontal = [&](const std::vector<std::vector<double>>& e, std::size_t i) {
    const double dn = (e[i][1] - truth[i][1]) * 6378137.0, de = (e[i][2] - truth[i][2]) * 6378137.0 * std::cos(truth[i][1]);
    return std::sqrt(dn * dn + de * de);
  };
  const std::size_t at60 = 6000;
  WARN("free-inertial demo: " << wall << " s wall; horizontal error at 60 s raw " << horizontal(raw, at60)
                              << " m, calibrated " << horizontal(cal, at60) << " m; at 600 s raw "
                              << horizontal(raw, 60000) << " m, calibrated " << horizontal(cal, 60000) << " m");
  CHECK(horizontal(cal, at60) < horizontal(raw, at60) / 10);
  CHECK(wall < 30.0);
}
