#include <catch2/catch.hpp>

#include "imanav/base/config_error.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

// sim_ima -> dataset_writer; `params` is the sim node's flow map body.
fs::path simulate(const std::string& name, const std::string& params) {
  const auto dir = freshDir(name);
  runGraph(dir, R"(graph: sim
nodes:
  sim: {plugin: sim_ima, params: {)" + params + R"(}}
  writer: {plugin: dataset_writer, params: {dir: ds}}
connections:
  - sim.imu -> writer.imu
  - sim.gnss -> writer.gnss
  - sim.truth_imu -> writer.truth_imu
  - sim.truth -> writer.truth
)", dir);
  return dir / "ds";
}

// Fields 1.. of every data line (the time column dropped).
std::vector<std::string> valuesOf(const fs::path& file, std::size_t first, std::size_t count) {
  std::vector<std::string> out;
  std::stringstream text(readFile(file));
  std::string line;
  std::getline(text, line);
  while (std::getline(text, line)) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    std::string joined;
    for (std::size_t i = first; i < first + count; ++i) joined += fields.at(i) + ",";
    out.push_back(joined);
  }
  return out;
}

}  // namespace

TEST_CASE("sim_ima: N IMU channels and truth at every epoch, GNSS at 1 Hz on IMU epochs", "[sim_ima]") {
  const auto ds = simulate("counts", "imu_count: 3, duration: 5, seed: 2");
  for (int k = 0; k < 3; ++k) CHECK(lineCount(ds / ("imu_" + std::to_string(k) + ".csv")) == 1 + 501);
  CHECK_FALSE(fs::exists(ds / "imu_3.csv"));
  CHECK(lineCount(ds / "truth.csv") == 1 + 501);
  CHECK(lineCount(ds / "gnss.csv") == 1 + 6);  // t = 0, 1, ..., 5 s
  const std::string meta = readFile(ds / "meta.yaml");
  CHECK(meta.find("imu_count: 3") != std::string::npos);
  CHECK(meta.find("imu_rate_hz: 100") != std::string::npos);
  CHECK(meta.find("gnss_rate_hz: 1") != std::string::npos);
  const auto gnss = readCsv(ds / "gnss.csv");
  CHECK(gnss[1][0] == 1.0);
  CHECK(gnss[1][7] == 2.5);  // default position sigma E
}

TEST_CASE("sim_ima: without errors and noise the samples are the truth's f_b and w_ib_b", "[sim_ima]") {
  const auto ds = simulate("ideal", "imu_count: 2, duration: 3, apply_errors: false, apply_noise: false");
  const auto truth_gyro = valuesOf(ds / "truth.csv", 14, 3);
  const auto truth_accel = valuesOf(ds / "truth.csv", 11, 3);
  for (const char* file : {"imu_0.csv", "imu_1.csv"}) {
    CHECK(valuesOf(ds / file, 1, 3) == truth_gyro);
    CHECK(valuesOf(ds / file, 4, 3) == truth_accel);
  }
}

TEST_CASE("sim_ima: errors and noise change the samples", "[sim_ima]") {
  const auto clean = simulate("clean", "imu_count: 1, duration: 2, apply_errors: false, apply_noise: false");
  const auto errors = simulate("errors", "imu_count: 1, duration: 2, apply_noise: false");
  const auto noisy = simulate("noisy", "imu_count: 1, duration: 2, apply_errors: false");
  const auto c = readCsv(clean / "imu_0.csv"), e = readCsv(errors / "imu_0.csv"), n = readCsv(noisy / "imu_0.csv");
  // IMU0 of Table 1 (reference, xi = 0): K_x = 0.997512, dA = (-0.00132,
  // -0.00366, -0.00534), bias_x = -0.10427 m/s^2; eq. (1) row x:
  // K_x (u_x + dA_z u_y - dA_y u_z) + b_x.
  const double expected = 0.997512 * (c[100][4] - 0.00534 * c[100][5] + 0.00366 * c[100][6]) - 0.10427;
  CHECK(e[100][4] == Approx(expected).margin(1e-9));
  CHECK(std::abs(e[100][4] - c[100][4]) > 0.05);
  CHECK(n[100][4] != c[100][4]);
  CHECK(std::abs(n[100][4] - c[100][4]) < 0.05);  // noise, not a bias
}

TEST_CASE("sim_ima: IMUs beyond the calibration table are drawn deterministically, independent of the seed", "[sim_ima]") {
  const auto a = simulate("ext-a", "imu_count: 7, duration: 1, apply_noise: false, seed: 1");
  const auto b = simulate("ext-b", "imu_count: 7, duration: 1, apply_noise: false, seed: 99");
  CHECK(readFile(a / "imu_6.csv") == readFile(b / "imu_6.csv"));
  CHECK(readFile(a / "imu_5.csv") != readFile(a / "imu_6.csv"));
  CHECK(readFile(a / "imu_5.csv") != readFile(a / "imu_0.csv"));
  const auto clean = simulate("ext-c", "imu_count: 1, duration: 1, apply_errors: false, apply_noise: false");
  // The drawn errors are of the table's size: accel bias within ~0.5 m/s^2.
  const auto c = readCsv(clean / "imu_0.csv"), e = readCsv(a / "imu_6.csv");
  for (int i = 4; i < 7; ++i) {
    CHECK(std::abs(e[50][i] - c[50][i]) > 1e-6);
    CHECK(std::abs(e[50][i] - c[50][i]) < 1.0);
  }
}

TEST_CASE("sim_ima: GNSS outages, latency-free rate and disabling GNSS", "[sim_ima]") {
  const auto ds = simulate("outage", "imu_count: 1, duration: 6, gnss_outages: [2, 4], gnss_rate_hz: 2");
  const auto g = readCsv(ds / "gnss.csv");
  std::vector<double> times;
  for (const auto& row : g) times.push_back(row[0]);
  CHECK(times == std::vector<double>{0, 0.5, 1, 1.5, 4, 4.5, 5, 5.5, 6});
  const auto none = simulate("nognss", "imu_count: 1, duration: 2, gnss_rate_hz: 0");
  CHECK(lineCount(none / "gnss.csv") == 1);
}

TEST_CASE("sim_ima: bad parameters are located ConfigErrors", "[sim_ima]") {
  const auto dir = freshDir("bad");
  auto run = [&](const std::string& params) {
    runGraph(dir, "graph: bad\nnodes:\n  sim: {plugin: sim_ima, params: {" + params +
                      "}}\n  w: {plugin: dataset_writer}\nconnections:\n  - sim.imu -> w.imu\n", dir);
  };
  auto message = [&](const std::string& params) -> std::string {
    try {
      run(params);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string odd = message("gnss_outages: [1, 2, 3]");
  CHECK(odd.find("graph.yaml:3:") != std::string::npos);
  CHECK(odd.find("pairs") != std::string::npos);
  const std::string rate = message("gnss_rate_hz: 3");
  CHECK(rate.find("whole number of IMU periods") != std::string::npos);
  const std::string motion = message("motion: nowhere.yaml");
  CHECK(motion.find("graph.yaml:3:") != std::string::npos);
  CHECK(motion.find("nowhere.yaml") != std::string::npos);
  CHECK(message("imu_count: 65").find("out of range") != std::string::npos);
  writeFile(dir / "broken-motion.yaml", "imu_rate: 100 Hz\ninitial: {latitude: 31 deg}\nsegments: [{type: warp, duration: 1 s}]\n");
  const std::string broken = message("motion: broken-motion.yaml");
  CHECK(broken.find("broken-motion.yaml:") != std::string::npos);
}
