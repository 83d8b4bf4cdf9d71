// nav_writer's formats in pipelines: KF-GINS navresult.nav and RTKLIB .pos
// written from YAML graphs with the time origin given once in `vars`, read
// back with the io readers; one producer per single-file format; a file
// complete after an error.
#include <catch2/catch.hpp>

#include <cmath>

#include "imanav/base/config_error.hpp"
#include "imanav/io/gps_time.hpp"
#include "imanav/io/kfgins.hpp"
#include "imanav/io/rtklib.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/nav/earth.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const fs::path kReplay = fs::path(IMANAV_SOURCE_DIR) / "tests/data/replay";

// One row of nav_writer's CSV as a state (columns t, lat, lon, h, vE vN vU, roll pitch yaw, qw qx qy qz).
nav::NavState csvState(const std::vector<double>& row) {
  nav::NavState s;
  s.t = fromSeconds(row[0]);
  s.llh = Eigen::Vector3d(row[1], row[2], row[3]);
  s.vel_enu = Eigen::Vector3d(row[4], row[5], row[6]);
  s.q_nb = Eigen::Quaterniond(row[10], row[11], row[12], row[13]);
  return s;
}

double horizontalErrorM(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = nav::llhDeltaToEnu(a, b - a);
  return std::hypot(d.x(), d.y());
}

std::string firstLine(const fs::path& file) {
  const std::string text = readFile(file);
  return text.substr(0, text.find('\n'));
}

}  // namespace

TEST_CASE("nav_writer: kfgins_nav and rtklib_pos of a simulated flight read back to its CSV", "[nav_writer]") {
  const auto d = freshDir("navfmt");
  const std::string yaml =
      "graph: formats\n"
      "vars: {week: 2086, sow: 259200.5}\n"
      "nodes:\n"
      "  sim: {plugin: sim_ima, params: {imu_count: 1, duration: 20, seed: 3}}\n"
      "  ins: {plugin: strapdown}\n"
      "  csv: {plugin: nav_writer}\n"
      "  kf: {plugin: nav_writer, params: {format: kfgins_nav, gps_week: \"${week}\", epoch_s: \"${sow}\"}}\n"
      "  pos: {plugin: nav_writer, params: {format: rtklib_pos, file: ins.pos, pos_time_decimals: 2,\n"
      "                                     gps_week: \"${week}\", epoch_s: \"${sow}\"}}\n"
      "connections:\n"
      "  - sim.imu[0] -> ins.imu\n  - sim.truth -> ins.init\n"
      "  - ins.nav -> csv.nav\n  - ins.nav -> kf.nav\n  - ins.nav -> pos.nav\n";
  runGraph(d, yaml, d);
  const auto rows = readCsv(d / "ins.csv");
  REQUIRE(rows.size() == 2001);  // 100 Hz over 20 s, the priming sample included

  CHECK_THAT(firstLine(d / "navresult.nav"), StartsWith("2086.000000000  259200.500000000 31.290000000    "));
  io::KfGinsNavOptions options;
  options.epoch_s = 259200.5;
  io::KfGinsNavReader reader(d / "navresult.nav", options);
  const auto states = io::readAll(reader);
  REQUIRE(states.size() == rows.size());
  double worst_position = 0, worst_velocity = 0, worst_attitude = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const nav::NavState expected = csvState(rows[k]);
    REQUIRE(states[k].t == expected.t);
    worst_position = std::max({worst_position, horizontalErrorM(expected.llh, states[k].llh),
                               std::abs(expected.llh.z() - states[k].llh.z())});
    worst_velocity = std::max(worst_velocity, (expected.vel_enu - states[k].vel_enu).norm());
    worst_attitude = std::max(worst_attitude, expected.q_nb.angularDistance(states[k].q_nb));
  }
  CHECK(worst_position < 1e-3);
  CHECK(worst_velocity < 1e-8);
  CHECK(worst_attitude < 1e-6);
  CHECK(worst_attitude > 0.0);  // the file is read, not the CSV again

  io::RtklibPosOptions pos_options;
  pos_options.epoch_gps = io::gpsTimeFromWeekSeconds(2086, Timestamp{259200'500'000'000});
  io::RtklibPosReader pos_reader(d / "ins.pos", pos_options);
  const auto fixes = io::readAll(pos_reader);
  CHECK(pos_reader.timeFormat() == io::RtklibTimeFormat::Calendar);
  REQUIRE(fixes.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); k += 97) {
    INFO("row " << k);
    const nav::NavState expected = csvState(rows[k]);
    CHECK(fixes[k].t == expected.t);
    CHECK(horizontalErrorM(expected.llh, fixes[k].llh) < 1e-3);
    CHECK((fixes[k].vel_enu - expected.vel_enu).norm() < 1e-5);
    CHECK(fixes[k].pos_std_enu == Eigen::Vector3d::Zero());  // strapdown solutions carry no covariance
  }
  const std::string pos_text = readFile(d / "ins.pos");
  CHECK(pos_text.find("\n2020/01/01 00:00:00.50 ") != std::string::npos);
  CHECK(pos_text.find("% Q: 5 for every solution") != std::string::npos);
}

TEST_CASE("nav_writer: a KF-GINS replay written with the replay's epoch, covariances as RTKLIB sigmas", "[nav_writer]") {
  const auto d = freshDir("navkf");
  const std::string r = kReplay.string() + "/";
  const std::string yaml =
      "graph: kf\n"
      "vars: {week: 2200, sow: 456300}\n"
      "nodes:\n"
      "  src: {plugin: csv_replay, params: {format: kfgins, path: \"" + r + "kfgins_imu.txt\", gnss_path: \"" + r +
      "kfgins_gnss_vel.txt\", epoch_s: \"${sow}\", kfgins_imu_rate_hz: 200}}\n"
      "  ins: {plugin: strapdown, params: {initial_llh_deg: [30.4447858054, 114.4718661162, 21.095]}}\n"
      "  gps: {plugin: gps_only}\n"
      "  kf: {plugin: nav_writer, params: {format: kfgins_nav, producer: ins, gps_week: \"${week}\", epoch_s: \"${sow}\"}}\n"
      "  pos: {plugin: nav_writer, params: {format: rtklib_pos, producer: gps, pos_time_format: week,\n"
      "                                     gps_week: \"${week}\", epoch_s: \"${sow}\"}}\n"
      "connections:\n"
      "  - src.imu[0] -> ins.imu\n  - src.gnss -> gps.gnss\n"
      "  - ins.nav -> kf.nav\n  - gps.nav -> kf.nav\n  - ins.nav -> pos.nav\n  - gps.nav -> pos.nav\n";
  runGraph(d, yaml, d);
  // The seconds of week are the IMU file's own times.
  CHECK_THAT(firstLine(d / "navresult.nav"), StartsWith("2200.000000000  456300.000000000 30.444785805    114.471866116   "));
  CHECK(lineCount(d / "navresult.nav") == lineCount(kReplay / "kfgins_imu.txt"));
  // The GNSS solutions' sigmas come back from the covariance gps_only put on them.
  io::RtklibPosOptions options;
  options.epoch_gps = io::gpsTimeFromWeekSeconds(2200, Timestamp{456300} * kNanosPerSecond);
  io::RtklibPosReader reader(d / "navresult.pos", options);
  const auto fixes = io::readAll(reader);
  io::KfGinsGnssReader gnss_reader(kReplay / "kfgins_gnss_vel.txt", {456300.0});
  const auto gnss = io::readAll(gnss_reader);
  REQUIRE(fixes.size() == gnss.size());
  CHECK(reader.timeFormat() == io::RtklibTimeFormat::WeekSeconds);
  for (std::size_t k = 0; k < gnss.size(); ++k) {
    INFO("fix " << k);
    CHECK(fixes[k].t == gnss[k].t);
    CHECK(horizontalErrorM(gnss[k].llh, fixes[k].llh) < 1e-3);
    CHECK((fixes[k].pos_std_enu - gnss[k].pos_std_enu).cwiseAbs().maxCoeff() < 5.1e-5);
    CHECK((fixes[k].vel_std_enu - gnss[k].vel_std_enu).cwiseAbs().maxCoeff() < 5.1e-6);
    CHECK((fixes[k].vel_enu - gnss[k].vel_enu).norm() < 1e-5);
  }
  CHECK(fixes[0].pos_std_enu.x() == Approx(0.009));
  CHECK_THAT(readFile(d / "navresult.pos"), Contains("\n2200 456300.000 "));
}

TEST_CASE("nav_writer: one producer per single-file format, and what was written survives an error", "[nav_writer]") {
  const auto d = freshDir("navone");
  const std::string head =
      "graph: one\n"
      "nodes:\n"
      "  sim: {plugin: sim_ima, params: {imu_count: 2, duration: 2}}\n"
      "  ins_{i}: {plugin: strapdown, count: 2}\n";
  const std::string wiring =
      "connections:\n  - sim.imu[{i}] -> ins_{i}.imu\n  - sim.truth -> ins_{i}.init\n  - ins_{i}.nav -> out.nav\n";
  CHECK_THROWS_WITH(runGraph(d, head + "  out: {plugin: nav_writer, params: {format: kfgins_nav}}\n" + wiring, d),
                    Contains("writes the solutions of one producer") && Contains("set producer: NAME"));
  // The first producer's solution of t = 0 was written before the run ended.
  CHECK(lineCount(d / "navresult.nav") == 1);
  CHECK_THAT(readFile(d / "navresult.nav"), StartsWith("0.000000000     0.000000000     31.290000000"));

  const auto e = freshDir("navprod");
  runGraph(e, head + "  out: {plugin: nav_writer, params: {format: kfgins_nav, producer: ins_1, file: ins_1.nav}}\n" + wiring, e);
  CHECK(lineCount(e / "ins_1.nav") == 201);
  CHECK(!fs::exists(e / "navresult.nav"));

  try {
    runGraph(e, head + "  out: {plugin: nav_writer, params: {file: x.nav}}\n" + wiring, e);
    FAIL("no throw");
  } catch (const ConfigError& error) {
    CHECK_THAT(error.what(), Contains("graph.yaml:5:") && Contains("format csv writes one file per producer"));
  }
}

TEST_CASE("nav_writer: an RTKLIB replay with its epoch in vars is written back at its own GPS times", "[nav_writer][csv_replay]") {
  const auto d = freshDir("navpos");
  const std::string yaml =
      "graph: pos\n"
      "vars: {week: 2086, sow: 259190}\n"
      "nodes:\n"
      "  src: {plugin: csv_replay, params: {format: rtklib, path: \"" + (kReplay / "rtklib_llh_week.pos").string() +
      "\", gps_week: \"${week}\", epoch_s: \"${sow}\"}}\n"
      "  gps: {plugin: gps_only}\n"
      "  pos: {plugin: nav_writer, params: {format: rtklib_pos, pos_time_format: week, pos_velocity: false,\n"
      "                                     gps_week: \"${week}\", epoch_s: \"${sow}\"}}\n"
      "connections:\n  - src.gnss -> gps.gnss\n  - gps.nav -> pos.nav\n";
  runGraph(d, yaml, d);
  io::RtklibPosReader original(kReplay / "rtklib_llh_week.pos");
  io::RtklibPosReader written(d / "navresult.pos");
  const auto a = io::readAll(original);
  const auto b = io::readAll(written);
  REQUIRE(a.size() == 28);
  REQUIRE(b.size() == a.size());
  CHECK(written.epochGps() == original.epochGps());  // the same absolute time of the first record
  for (std::size_t k = 0; k < a.size(); ++k) {
    INFO("fix " << k);
    CHECK(b[k].t == a[k].t);
    CHECK(horizontalErrorM(a[k].llh, b[k].llh) < 1e-3);
    CHECK((b[k].pos_std_enu - a[k].pos_std_enu).cwiseAbs().maxCoeff() < 5.1e-5);
  }
  // t = 0 is the vars' epoch, 10 s before the first record: the replay's first fix is stamped 10 s.
  CHECK_THAT(readFile(d / "navresult.pos"), Contains("\n2086 259200.000 "));
  const auto rerun = freshDir("navpos0");
  runGraph(rerun, yaml, rerun, {"nodes.src.params.gps_week=-1"});
  io::RtklibPosReader shifted(rerun / "navresult.pos");
  io::readAll(shifted);
  CHECK(*shifted.epochGps() == *original.epochGps() - 10 * kNanosPerSecond);  // t = 0 at the first record now
}
