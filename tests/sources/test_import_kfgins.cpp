// `imanav import kfgins`: a KF-GINS user's files and configuration as they
// are (a simulated car drive written in KF-GINS's formats: FRD increments,
// NED, degrees, deg/h, mGal, ppm), imported, run, and the navresult.nav read
// back against the truth.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "imanav/io/dataset.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/rtklib.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/trajectory.hpp"
#include "imanav/runtime/messages.hpp"
#include "imanav/runtime/run_summary.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSow = 456300.0;

nav::MotionDefinition drive() {
  nav::MotionDefinition d;
  d.imu_rate = 100.0;
  d.initial_llh = Eigen::Vector3d(30.44 * kDeg, 114.47 * kDeg, 20.9);
  d.initial_attitude = nav::EulerAngles{185.7 * kDeg - 2 * std::numbers::pi, -2.0 * kDeg, 0.85 * kDeg};
  d.segments.push_back({nav::SegmentType::kStatic, 10.0});
  nav::MotionSegment go{nav::SegmentType::kAccelerate, 10.0};
  go.speed_change = 10.0;
  d.segments.push_back(go);
  nav::MotionSegment turn{nav::SegmentType::kTurn, 20.0};
  turn.heading_change = 90.0 * kDeg;
  d.segments.push_back(turn);
  d.segments.push_back({nav::SegmentType::kCruise, 20.0});
  return d;
}

struct Recording {
  std::vector<nav::TruthSample> truth;
  std::size_t fixes = 0;
};

// KF-GINS files: IMU (time, dtheta FRD rad, dvel FRD m/s) with a 50 deg/h,
// 2000 mGal bias and 300 ppm scale error; GNSS 7 columns (time, lat, lon deg,
// h, std N E D) at 1 Hz with 2 cm noise.
Recording writeKfGinsFiles(const fs::path& dir) {
  Recording r;
  r.truth = nav::generateTrajectory(drive());
  nav::ImuDeterministicErrors errors;
  const Eigen::Matrix3d frd_to_rfu = io::kfginsFrdToRfu();
  errors.gyro.bias = frd_to_rfu * Eigen::Vector3d(50.0, -40.0, 30.0) * kDeg / 3600.0;
  errors.accel.bias = frd_to_rfu * Eigen::Vector3d(2000.0, -1500.0, 1000.0) * 1e-5;
  errors.gyro.scale = Eigen::Vector3d::Constant(1.0 + 300e-6);
  nav::ImuNoiseModel noise;
  noise.gyro.white = 0.1 * kDeg / 60.0;
  noise.accel.white = 0.1 / 60.0;
  nav::ImuSimulator imu(errors, noise, 3);
  GaussianRng rng(5);
  std::FILE* imu_file = std::fopen((dir / "imu.txt").c_str(), "w");
  std::FILE* gnss_file = std::fopen((dir / "gnss.txt").c_str(), "w");
  for (std::size_t k = 1; k < r.truth.size(); ++k) {
    nav::ImuMeasurement m;
    m.t = r.truth[k].nav.t;
    m.gyro = r.truth[k].w_ib_b;
    m.accel = r.truth[k].f_b;
    const nav::ImuMeasurement raw = imu.apply(m, 0.01);
    const Eigen::Vector3d dtheta = frd_to_rfu * raw.gyro * 0.01, dvel = frd_to_rfu * raw.accel * 0.01;
    const double t = kSow + toSeconds(m.t);
    std::fprintf(imu_file, "%.9f %.12e %.12e %.12e %.12e %.12e %.12e\n", t, dtheta.x(), dtheta.y(), dtheta.z(), dvel.x(),
                 dvel.y(), dvel.z());
    if (k % 100 == 0 && k + 1 < r.truth.size()) {
      // A receiver's own time: 3.7 ms after the IMU epoch, the truth interpolated there.
      const double a = 0.37;
      const Eigen::Vector3d at = (1 - a) * r.truth[k].nav.llh + a * r.truth[k + 1].nav.llh;
      const Eigen::Vector3d llh = at + nav::enuToLlhDelta(at, 0.02 * Eigen::Vector3d(rng(), rng(), rng()));
      std::fprintf(gnss_file, "%.4f %.10f %.10f %.4f 0.02 0.02 0.02\n", t + 0.0037, llh.x() / kDeg, llh.y() / kDeg,
                   llh.z());
      ++r.fixes;
    }
  }
  std::fclose(imu_file);
  std::fclose(gnss_file);
  const nav::EulerAngles a = nav::eulerFromQuat(r.truth[0].nav.q_nb);
  std::ofstream config(dir / "kf-gins.yaml");
  config << "# KF-GINS configuration file\nimupath: \"imu.txt\"\ngnsspath: \"gnss.txt\"\noutputpath: \"./results\"\n"
         << "imudatalen: 7\nimudatarate: 100\nstarttime: " << kSow << "\nendtime: -1\n"
         << "initpos: [ 30.44, 114.47, 20.9 ]\ninitvel: [ 0.0, 0.0, 0.0 ]\n"
         << "initatt: [ " << a.roll / kDeg << ", " << a.pitch / kDeg << ", " << a.yaw / kDeg + 360.0 << " ]\n"
         << "initgyrbias: [ 50, -40, 30 ]\ninitaccbias: [ 2000, -1500, 1000 ]\n"
         << "initgyrscale: [ 300, 300, 300 ]\ninitaccscale: [ 0, 0, 0 ]\n"
         << "initposstd: [ 0.05, 0.05, 0.1 ]\ninitvelstd: [ 0.05, 0.05, 0.05 ]\ninitattstd: [ 0.1, 0.1, 0.5 ]\n"
         << "imunoise:\n  arw: [0.1, 0.1, 0.1]\n  vrw: [0.1, 0.1, 0.1]\n  gbstd: [5.0, 5.0, 5.0]\n"
         << "  abstd: [50.0, 50.0, 50.0]\n  gsstd: [300.0, 300.0, 300.0]\n  asstd: [300.0, 300.0, 300.0]\n"
         << "  corrtime: 1.0\n\nantlever: [ 0.0, 0.0, 0.0 ]\n";
  return r;
}

}  // namespace

TEST_CASE("imanav import kfgins: a KF-GINS configuration runs as it is and writes navresult.nav", "[import]") {
  const fs::path dir = freshDir("kfgins_import");
  const Recording rec = writeKfGinsFiles(dir);
  std::string output;
  REQUIRE(runImanav("import kfgins " + (dir / "kf-gins.yaml").string() + " --out " + (dir / "pipeline.yaml").string(),
                    &output) == 0);
  CHECK_THAT(output, Catch::Contains("pipeline written"));
  // gsstd/asstd given: KF-GINS' 21 states (biases and scale factors).
  CHECK_THAT(readFile(dir / "pipeline.yaml"), Catch::Contains("error_states: biases_scales"));
  CHECK(fs::exists(dir / "pipeline-noise.yaml"));
  CHECK(fs::exists(dir / "pipeline-calibration.yaml"));

  REQUIRE(runImanav("run " + (dir / "pipeline.yaml").string() + " --out " + (dir / "out").string(), &output) == 0);
  io::KfGinsNavOptions options;
  options.epoch_s = kSow;
  io::KfGinsNavReader nav((dir / "out" / "navresult.nav"), options);
  std::size_t rows = 0, matched = 0;
  double sum_h2 = 0.0, max_h = 0.0, max_yaw = 0.0;
  while (const auto state = nav.next()) {
    ++rows;
    const std::size_t k = static_cast<std::size_t>(std::llround(toSeconds(state->t) * 100.0));
    if (k >= rec.truth.size() || rec.truth[k].nav.t != state->t) continue;
    ++matched;
    const auto& truth = rec.truth[k].nav;
    const Eigen::Vector3d d = nav::llhDeltaToEnu(truth.llh, state->llh - truth.llh);
    sum_h2 += d.head<2>().squaredNorm();
    max_h = std::max(max_h, d.head<2>().norm());
    max_yaw = std::max(max_yaw, std::abs(nav::wrapAngle(nav::eulerFromQuat(state->q_nb).yaw - nav::eulerFromQuat(truth.q_nb).yaw)));
  }
  const double rmse = std::sqrt(sum_h2 / static_cast<double>(std::max<std::size_t>(matched, 1)));
  INFO("rows " << rows << ", horizontal RMSE " << rmse << " m, max " << max_h << " m, max yaw error " << max_yaw / kDeg << " deg");
  CHECK(rows > 5990);
  CHECK(matched == rows);
  CHECK(rmse < 0.1);
  CHECK(max_h < 0.3);
  CHECK(max_yaw < 0.5 * kDeg);
  // Every fix, though stamped between IMU epochs, is used at the epoch after
  // it and says so in that epoch's flags.
  const auto solutions = readCsv(dir / "out" / "ins.csv");
  std::size_t aided = 0;
  for (const auto& row : solutions) aided += (static_cast<std::uint32_t>(row[14]) & kNavGnssAided) ? 1 : 0;
  CHECK(aided == rec.fixes);
  CHECK(rec.fixes >= 59);

  // Scored against a reference trajectory file (KF-GINS navresult layout, 10 Hz)
  // replayed beside the data: no truth input, no script.
  {
    io::KfGinsNavWriter reference(dir / "reference.nav", io::KfGinsNavWriterOptions{fromSeconds(kSow)});
    for (std::size_t k = 10; k < rec.truth.size(); k += 10) reference.write(rec.truth[k].nav);
    reference.close();
  }
  writeFile(dir / "scored.yaml", "include: pipeline.yaml\nnodes:\n"
                                 "  replay: {params: {reference_path: reference.nav}}\n"
                                 "  metrics: {plugin: metrics}\n"
                                 "connections:\n  - replay.truth -> metrics.truth\n  - ins.nav -> metrics.nav\n");
  REQUIRE(runImanav("run " + (dir / "scored.yaml").string() + " --out " + (dir / "scored").string(), &output) == 0);
  const auto scored = readRunSummary((dir / "scored" / "summary.json").string()).pipelines.at("ins");
  double sum10 = 0.0;
  std::size_t n10 = 0;
  io::KfGinsNavReader again((dir / "out" / "navresult.nav"), options);
  while (const auto state = again.next()) {
    const std::size_t k = static_cast<std::size_t>(std::llround(toSeconds(state->t) * 100.0));
    if (k % 10 != 0) continue;
    const auto& truth = rec.truth[k].nav;
    sum10 += nav::llhDeltaToEnu(truth.llh, state->llh - truth.llh).head<2>().squaredNorm();
    ++n10;
  }
  CHECK(scored.values.at("samples") == Approx(static_cast<double>(n10)));
  CHECK(scored.values.at("horizontal_rmse") == Approx(std::sqrt(sum10 / static_cast<double>(n10))).epsilon(1e-3));

  // The same against an RTKLIB .pos reference (no attitude), keeping its Q = 1 records only.
  {
    io::RtklibPosWriterOptions o;
    o.time_format = io::RtklibTimeFormat::WeekSeconds;
    o.epoch_gps = fromSeconds(kSow);
    io::RtklibPosWriter reference(dir / "reference.pos", o);
    for (std::size_t k = 10; k < rec.truth.size(); k += 10) {
      io::RtklibSolution fix;
      fix.t = rec.truth[k].nav.t;
      fix.llh = rec.truth[k].nav.llh;
      fix.vel_enu = rec.truth[k].nav.vel_enu;
      fix.quality = (k / 10) % 7 == 0 ? 2 : 1;
      reference.write(fix);
    }
    reference.close();
  }
  writeFile(dir / "scored_pos.yaml", "include: pipeline.yaml\nnodes:\n"
                                     "  replay: {params: {reference_path: reference.pos, reference_format: rtklib, gps_week: 0}}\n"
                                     "  metrics: {plugin: metrics}\n"
                                     "connections:\n  - replay.truth -> metrics.truth\n  - ins.nav -> metrics.nav\n");
  REQUIRE(runImanav("run " + (dir / "scored_pos.yaml").string() + " --out " + (dir / "scored_pos").string(), &output) == 0);
  const auto pos = readRunSummary((dir / "scored_pos" / "summary.json").string()).pipelines.at("ins");
  double sum_q1 = 0.0;
  std::size_t n_q1 = 0;
  io::KfGinsNavReader third((dir / "out" / "navresult.nav"), options);
  while (const auto state = third.next()) {
    const std::size_t k = static_cast<std::size_t>(std::llround(toSeconds(state->t) * 100.0));
    if (k % 10 != 0 || (k / 10) % 7 == 0) continue;
    const auto& truth = rec.truth[k].nav;
    sum_q1 += nav::llhDeltaToEnu(truth.llh, state->llh - truth.llh).head<2>().squaredNorm();
    ++n_q1;
  }
  CHECK(pos.values.at("samples") == Approx(static_cast<double>(n_q1)));
  CHECK(pos.values.at("horizontal_rmse") == Approx(std::sqrt(sum_q1 / static_cast<double>(n_q1))).epsilon(0.02));
  CHECK(pos.values.count("attitude_rmse") == 0);  // an RTKLIB reference has no attitude to score
}

TEST_CASE("imanav import kfgins: a mistyped or unknown key is refused at its line", "[import]") {
  const fs::path dir = freshDir("kfgins_import_bad");
  writeFile(dir / "imu.txt", "0 0 0 0 0 0 0\n");
  writeFile(dir / "gnss.txt", "0 30 114 20 1 1 1\n");
  const std::string base = "imupath: imu.txt\ngnsspath: gnss.txt\nimudatarate: 200\ninitpos: [30, 114, 20]\ninitatt: [0, 0, 0]\n";
  writeFile(dir / "typo.yaml", base + "imunoise: {arw: [1, 1, 1], vrw: [1, 1, 1]}\ninitvelstdd: [1, 1, 1]\n");
  std::string output;
  CHECK(runImanav("import kfgins " + (dir / "typo.yaml").string() + " --out " + (dir / "p.yaml").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("typo.yaml:7:1: error: KF-GINS configuration: unknown key 'initvelstdd'"));
  writeFile(dir / "noise.yaml", base + "imunoise: {arw: [1, 1], vrw: [1, 1, 1]}\n");
  CHECK(runImanav("import kfgins " + (dir / "noise.yaml").string() + " --out " + (dir / "p.yaml").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("noise.yaml:6:17: error: expected a list of 3 numbers"));
  writeFile(dir / "missing.yaml", "imupath: nowhere.txt\ngnsspath: gnss.txt\nimudatarate: 200\ninitpos: [30, 114, 20]\n"
                                  "initatt: [0, 0, 0]\nimunoise: {arw: [1, 1, 1], vrw: [1, 1, 1]}\n");
  CHECK(runImanav("import kfgins " + (dir / "missing.yaml").string() + " --out " + (dir / "p.yaml").string(), &output) == 2);
  CHECK_THAT(output, Catch::Contains("imupath 'nowhere.txt' not found"));
}

TEST_CASE("reference scoring: a .pos of the antenna without velocity, and an imanav truth.csv", "[import][reference]") {
  const fs::path dir = freshDir("reference_scoring");
  const Recording rec = writeKfGinsFiles(dir);
  std::string output;
  REQUIRE(runImanav("import kfgins " + (dir / "kf-gins.yaml").string() + " --out " + (dir / "pipeline.yaml").string(),
                    &output) == 0);
  // The antenna 0.5 m forward, 0.2 m right and 0.8 m above the IMU (F R D:
  // [0.5, 0.2, -0.8]), every 0.1 s, in a .pos without velocity columns; the
  // IMU's truth in an imanav truth.csv.
  const Eigen::Vector3d lever_rfu(0.2, 0.5, 0.8);
  {
    io::RtklibPosWriterOptions o;
    o.time_format = io::RtklibTimeFormat::WeekSeconds;
    o.epoch_gps = fromSeconds(kSow);
    o.velocity = false;
    io::RtklibPosWriter antenna(dir / "antenna.pos", o);
    io::DatasetMeta meta;
    io::DatasetWriter truth(dir / "reference", meta);
    for (std::size_t k = 10; k < rec.truth.size(); k += 10) {
      const nav::NavState& s = rec.truth[k].nav;
      io::RtklibSolution fix;
      fix.t = s.t;
      fix.llh = s.llh + nav::enuToLlhDelta(s.llh, s.q_nb.toRotationMatrix() * lever_rfu);
      fix.quality = 1;
      antenna.write(fix);
      truth.write(rec.truth[k]);
    }
    antenna.close();
    truth.close();
  }
  auto score = [&](const std::string& name, const std::string& replay, const std::string& metrics) {
    writeFile(dir / (name + ".yaml"), "include: pipeline.yaml\nnodes:\n  replay: {params: {" + replay +
                                          "}}\n  metrics: {plugin: metrics, params: {" + metrics +
                                          "}}\nconnections:\n  - replay.truth -> metrics.truth\n  - ins.nav -> metrics.nav\n");
    REQUIRE(runImanav("run " + (dir / (name + ".yaml")).string() + " --out " + (dir / name).string(), &output) == 0);
    return readRunSummary((dir / name / "summary.json").string()).pipelines.at("ins");
  };
  const std::string pos = "reference_path: antenna.pos, reference_format: rtklib, gps_week: 0";
  const auto with_lever = score("with_lever", pos, "reference_lever_arm: [0.5, 0.2, -0.8], reference_body_frame: frd");
  const auto without = score("without_lever", pos, "");
  const auto truth_csv = score("truth_csv", "reference_path: reference/truth.csv, reference_format: imanav_truth", "");
  INFO("horizontal RMSE against the antenna .pos with the lever arm " << with_lever.values.at("horizontal_rmse")
       << " m, without " << without.values.at("horizontal_rmse") << " m; against truth.csv "
       << truth_csv.values.at("horizontal_rmse") << " m");
  // The lever arm moves the solution onto the antenna: the same score as the IMU against its own truth.
  CHECK(with_lever.values.at("horizontal_rmse") == Approx(truth_csv.values.at("horizontal_rmse")).epsilon(0.05));
  CHECK(without.values.at("horizontal_rmse") > 0.4);  // the 0.54 m horizontal offset
  CHECK(with_lever.values.at("samples") == truth_csv.values.at("samples"));
  CHECK(with_lever.values.count("velocity_rmse") == 0);  // no velocity in the .pos: not scored
  CHECK(with_lever.values.count("attitude_rmse") == 0);
  CHECK(truth_csv.values.count("velocity_rmse") == 1);
  CHECK(truth_csv.values.count("attitude_rmse") == 1);
  CHECK(truth_csv.values.at("horizontal_rmse") < 0.1);
}
