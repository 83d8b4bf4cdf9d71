// The recorded-data path end to end, as a user runs it, on the simulated car
// drive (`imanav sim-drive`: 380 s, 30 s static, an uncalibrated MEMS IMU,
// 4 Hz fixes of the antenna 3.7 ms after the IMU epochs, KF-GINS files):
// generate, `imanav import kfgins`, then `imanav run` of a wrapper graph that
// includes the imported pipeline and adds ten 15 s GNSS outages (gnss_outage)
// and metrics nodes scoring against truth.nav (csv_replay reference_path).
// The pipeline is changed at the YAML level only (the wrapper's nodes,
// `disconnect:` and `--set` overrides). The numbers
// are in docs/results.md, "Simulated car drive (KF-GINS formats)".
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "imanav/io/kfgins.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/runtime/run_summary.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

constexpr double kSow = 456300.0;
// Ten 15 s outages, 30 s apart, from 70 s: all in the moving part of the drive.
const std::string kWindows = "window_start: 70 s, window_length: 15 s, window_period: 30 s, window_count: 10";

std::map<std::string, double> scores(const fs::path& summary) {
  return readRunSummary(summary.string()).pipelines.at("ins").values;
}

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }
double largest(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

}  // namespace

TEST_CASE("imanav sim-drive writes a car drive in KF-GINS files that replay as written", "[sim_drive]") {
  const fs::path dir = freshDir("sim_drive_files");
  std::string output;
  REQUIRE(runImanav("sim-drive --seed 4 --duration 60 --out " + dir.string(), &output) == 0);
  INFO(output);
  CHECK_THAT(output, Catch::Contains("6000 IMU samples, 240 GNSS fixes, 6001 reference states"));
  // Deterministic: the same seed writes the same bytes, another seed other noise.
  REQUIRE(runImanav("sim-drive --seed 4 --duration 60 --out " + (dir / "again").string(), &output) == 0);
  REQUIRE(runImanav("sim-drive --seed 5 --duration 60 --out " + (dir / "other").string(), &output) == 0);
  for (const char* f : {"imu.txt", "gnss.txt", "truth.nav"}) {
    CHECK(readFile(dir / f) == readFile(dir / "again" / f));
  }
  CHECK(readFile(dir / "imu.txt") != readFile(dir / "other" / "imu.txt"));
  CHECK(readFile(dir / "truth.nav") == readFile(dir / "other" / "truth.nav"));

  // The files read back with the KF-GINS readers: IMU at 100 Hz from 0.01 s,
  // FRD increments of a static, levelled-by-the-road IMU (f ~ g up, i.e. -z FRD).
  io::KfGinsImuOptions imu_options;
  imu_options.rate_hz = 100.0;
  imu_options.epoch_s = kSow;
  io::KfGinsImuReader imu(dir / "imu.txt", imu_options);
  std::size_t samples = 0;
  while (const auto m = imu.next()) {
    if (samples == 0) CHECK(m->t == fromSeconds(0.01));
    if (toSeconds(m->t) < 29.0) CHECK(m->accel.z() == Approx(9.8).margin(0.2));  // RFU up
    ++samples;
  }
  CHECK(samples == 6000);
  // Fixes at 4 Hz, 3.7 ms after the IMU epochs; the antenna 1.2 m ahead of,
  // 0.3 m right of and 1.1 m above the IMU (default --lever-arm, FRD).
  io::KfGinsGnssReader gnss(dir / "gnss.txt", io::KfGinsGnssOptions{kSow});
  io::KfGinsNavReader truth(dir / "truth.nav", io::KfGinsNavOptions{kSow});
  std::vector<nav::NavState> states;
  while (const auto s = truth.next()) states.push_back(*s);
  REQUIRE(states.size() == 6001);
  std::size_t fixes = 0;
  double lever_error = 0.0;
  while (const auto f = gnss.next()) {
    CHECK(f->t == fromSeconds(0.25 * static_cast<double>(fixes)) + 3'700'000);
    CHECK_FALSE(f->has_velocity);
    const auto& s = states.at(static_cast<std::size_t>(fixes) * 25);
    const Eigen::Vector3d d = nav::llhDeltaToEnu(s.llh, f->llh - s.llh);  // antenna - IMU, ENU
    const Eigen::Vector3d lever = s.q_nb.toRotationMatrix().transpose() * d;  // in RFU
    if (toSeconds(f->t) < 29.0) lever_error = std::max(lever_error, (lever - Eigen::Vector3d(0.3, 1.2, 1.1)).head<2>().norm());
    ++fixes;
  }
  CHECK(fixes == 240);
  CHECK(lever_error < 0.1);  // 2 cm noise
  const std::string config = readFile(dir / "kf-gins.yaml");
  CHECK_THAT(config, Catch::Contains("antlever: [1.2, 0.3, -1.1]"));
  CHECK_THAT(config, Catch::Contains("starttime: 456300"));

  // Bad options are refused with what to give.
  CHECK(runImanav("sim-drive --gnss-rate 3 --out " + (dir / "bad").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("--gnss-rate: the GNSS period must be a whole number of IMU periods"));
  CHECK(runImanav("sim-drive nowhere.yaml --out " + (dir / "bad").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("file not found: nowhere.yaml"));
}

TEST_CASE("simulated car drive in KF-GINS files: imported, 10 x 15 s outages, scored against truth.nav", "[sim_drive]") {
  std::vector<double> as_is, aligned, oracle, navigation, biases, aided;
  for (const int seed : {1, 2, 3, 4, 5}) {
    const fs::path dir = freshDir("sim_drive_" + std::to_string(seed));
    std::string output;
    REQUIRE(runImanav("sim-drive --seed " + std::to_string(seed) + " --out " + dir.string(), &output) == 0);
    CHECK_THAT(output, Catch::Contains("38000 IMU samples, 1520 GNSS fixes"));
    REQUIRE(runImanav("import kfgins " + (dir / "kf-gins.yaml").string() + " --out " + (dir / "pipeline.yaml").string(),
                      &output) == 0);
    const std::string pipeline = readFile(dir / "pipeline.yaml");
    CHECK_THAT(pipeline, Catch::Contains("error_states: biases_scales"));
    CHECK_THAT(pipeline, Catch::Contains("body_frame: frd"));
    CHECK_THAT(pipeline, Catch::Contains("initialization: config"));

    writeFile(dir / "outages.yaml",
              "include: pipeline.yaml\nnodes:\n"
              "  replay: {params: {reference_path: truth.nav, reference_format: kfgins_nav}}\n"
              "  cut: {plugin: gnss_outage, params: {" + kWindows + "}}\n"
              "  metrics: {plugin: metrics, params: {series: false}}\n"
              "  outages: {plugin: metrics, params: {summary: summary-outages.json, series: false, " + kWindows + "}}\n"
              "disconnect:\n  - replay.gnss -> ins.gnss\n"
              "connections:\n  - replay.gnss -> cut.gnss\n  - cut.gnss -> ins.gnss\n"
              "  - replay.truth -> metrics.truth\n  - ins.nav -> metrics.nav\n"
              "  - replay.truth -> outages.truth\n  - ins.nav -> outages.nav\n");
    writeFile(dir / "aided.yaml",
              "include: pipeline.yaml\nnodes:\n"
              "  replay: {params: {reference_path: truth.nav}}\n"
              "  metrics: {plugin: metrics, params: {series: false}}\n"
              "connections:\n  - replay.truth -> metrics.truth\n  - ins.nav -> metrics.nav\n");
    // used: the fixes the filter used or gated, of the 919 it could use
    // (1520 fixes, 600 in the outages at 60 per 15 s window, and the first, at
    // 0.0037 s, before the first solution: the IMU sample at 0.01 s primes the
    // mechanization).
    auto outageRun = [&](const std::string& name, const std::string& sets, bool aligned_start = false) {
      const fs::path out = dir / name;
      REQUIRE(runImanav("run " + (dir / "outages.yaml").string() + " --out " + out.string() + sets, &output) == 0);
      const auto whole = scores(out / "summary.json");
      const double used = whole.at("gnss_aided") + whole.at("gnss_rejected");
      if (aligned_start) {
        CHECK(used < 919 - 120);  // the 30 s static start and the first metres are the alignment's
      } else {
        CHECK(used == 919);
      }
      const auto inside = scores(out / "summary-outages.json");
      CHECK(inside.at("samples") == 10 * 1501);  // each window's 15 s at 100 Hz, both ends
      return std::pair{inside.at("horizontal_rmse"), whole.at("gnss_aided")};
    };
    const auto [a, a_aided] = outageRun("as_is", "");
    [[maybe_unused]] const auto [b, b_aided] = outageRun("aligned", " --set nodes.ins.params.initialization=align", true);
    const auto [c, c_aided] = outageRun("oracle", " --set nodes.ins.params.calibration=builtin:calibration/car-mems.yaml");
    [[maybe_unused]] const auto [d, d_aided] = outageRun("navigation", " --set nodes.ins.params.error_states=navigation");
    [[maybe_unused]] const auto [e, e_aided] = outageRun("biases", " --set nodes.ins.params.error_states=biases");
    // With bias states no fix after an outage is gated.
    CHECK(a_aided == 919);
    CHECK(c_aided == 919);
    as_is.push_back(a);
    aligned.push_back(b);
    oracle.push_back(c);
    navigation.push_back(d);
    biases.push_back(e);
    REQUIRE(runImanav("run " + (dir / "aided.yaml").string() + " --out " + (dir / "aided").string(), &output) == 0);
    const auto all = scores(dir / "aided" / "summary.json");
    CHECK(all.at("gnss_aided") >= 1500);
    CHECK(all.at("gnss_aided") + all.at("gnss_rejected") == 1519);
    aided.push_back(all.at("horizontal_rmse"));
    std::printf("sim-drive seed %d: horizontal RMSE in the outages: as imported %.3f m, aligned %.3f m, oracle %.3f m, "
                "9 states %.3f m, 15 states %.3f m; every fix %.4f m\n",
                seed, as_is.back(), aligned.back(), oracle.back(), navigation.back(), biases.back(), aided.back());
  }
  INFO("as imported " << mean(as_is) << " m, aligned " << mean(aligned) << " m, oracle " << mean(oracle)
                      << " m, 9 states " << mean(navigation) << " m, 15 states " << mean(biases) << " m, aided " << mean(aided) << " m (means of 5 seeds)");
  CHECK(largest(as_is) < 1.0);
  // Aligned on the data (the position moved from the antenna to the IMU: a
  // first fix 1.2 m off raised the whole covariance 400-fold and the filter
  // never recovered, 2.3-1520 m before).
  CHECK(largest(aligned) < 1.0);
  CHECK(largest(oracle) < 1.0);
  CHECK(largest(biases) < 1.0);
  CHECK(largest(aided) < 0.05);
  // The bias states are what holds the outages: the paper's 9 states drift away.
  CHECK(mean(navigation) > 4.0 * mean(as_is));
  // The criterion: the bias-estimating filter within 1.5x of the oracle.
  CHECK(mean(as_is) < 1.5 * mean(oracle));
}

TEST_CASE("a wrong GNSS fix in a recording: the alignment skips it and the run is as good as without", "[sim_drive]") {
  // The mutation probe's silent divergence (docs/reliability.md): one fix of
  // gnss.txt moved by 0.01 deg of latitude (1.1 km), a plausible value. The
  // alignment took the track from it (a speed of 4,400 m/s) and the filter
  // ran off to 1e26 m with an exit status of 0.
  const fs::path dir = freshDir("sim_drive_wrong_fix");
  std::string output;
  REQUIRE(runImanav("sim-drive --seed 4 --duration 60 --out " + dir.string(), &output) == 0);
  REQUIRE(runImanav("import kfgins " + (dir / "kf-gins.yaml").string() + " --out " + (dir / "pipeline.yaml").string(),
                    &output) == 0);
  writeFile(dir / "aided.yaml",
            "include: pipeline.yaml\nnodes:\n"
            "  ins: {params: {initialization: align}}\n"
            "  replay: {params: {reference_path: truth.nav}}\n"
            "  metrics: {plugin: metrics, params: {series: false}}\n"
            "connections:\n  - replay.truth -> metrics.truth\n  - ins.nav -> metrics.nav\n");
  const std::string clean_fixes = readFile(dir / "gnss.txt");
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < clean_fixes.size();) {
    const std::size_t end = clean_fixes.find('\n', at);
    lines.push_back(clean_fixes.substr(at, end - at));
    at = end == std::string::npos ? clean_fixes.size() : end + 1;
  }
  REQUIRE(lines.size() == 240);
  auto run = [&](const std::string& name) {
    const fs::path out = dir / name;
    REQUIRE(runImanav("run " + (dir / "aided.yaml").string() + " --out " + out.string(), &output) == 0);
    return readRunSummary((out / "summary.json").string()).pipelines.at("ins").values.at("horizontal_rmse");
  };
  const double clean = run("clean");
  CHECK(clean < 0.5);
  // The first fix (standing), and each fix of the first metres where the
  // alignment takes its heading (30-34 s).
  std::vector<std::size_t> wrong = {0};
  for (std::size_t k = 120; k <= 136; ++k) wrong.push_back(k);
  double worst = 0.0;
  for (const std::size_t k : wrong) {
    std::vector<std::string> fields;
    std::istringstream split(lines[k]);
    for (std::string f; split >> f;) fields.push_back(f);
    REQUIRE(fields.size() == 7);
    char lat[32];
    std::snprintf(lat, sizeof lat, "%.9f", std::stod(fields[1]) + 0.01);
    fields[1] = lat;
    std::string line;
    for (const std::string& f : fields) line += (line.empty() ? "" : " ") + f;
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i) text += (i == k ? line : lines[i]) + "\n";
    writeFile(dir / "gnss.txt", text);
    const double rmse = run("wrong-" + std::to_string(k));
    INFO("fix " << k << " 1.1 km off: horizontal RMSE " << rmse << " m, clean " << clean << " m");
    CHECK(rmse < clean + 0.2);
    worst = std::max(worst, rmse);
  }
  // Cut after 29 fixes (7 s, standing): a valid recording too short to
  // align on; the error says what the alignment saw.
  std::string short_fixes;
  for (std::size_t i = 0; i < 29; ++i) short_fixes += lines[i] + "\n";
  writeFile(dir / "gnss.txt", short_fixes);
  CHECK(runImanav("run " + (dir / "aided.yaml").string() + " --out " + (dir / "short").string(), &output) != 0);
  CHECK_THAT(output, Catch::Contains("the initial alignment never completed: it needs GNSS fixes at a horizontal "
                                     "speed of at least 3 m/s; it saw 6000 IMU samples (0.01-60 s) and 29 valid GNSS "
                                     "fixes (0.0037-7.0037 s), the fastest track"));
  writeFile(dir / "gnss.txt", clean_fixes);
  std::printf("sim-drive seed 4, one fix 1.1 km off (%zu cases): horizontal RMSE at most %.4f m, clean %.4f m\n",
              wrong.size(), worst, clean);
}
