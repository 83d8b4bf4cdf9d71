#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "imanav/runtime/logging.hpp"
#include "imanav/runtime/plugin.hpp"
#include "sources_fixtures.hpp"

using namespace imanav;
using namespace imanav::test;

namespace {

constexpr double kEarthRadius = 6378137.0;

struct TrackError {
  double max_position = 0.0;  // m
  double max_velocity = 0.0;  // m/s
  double max_attitude = 0.0;  // rad, largest quaternion component difference x 2
  std::size_t rows = 0;
};

// Compares a nav_writer CSV with truth.csv row by row (same times).
TrackError compare(const fs::path& estimate, const fs::path& truth) {
  const auto e = readCsv(estimate), t = readCsv(truth);
  TrackError r;
  REQUIRE(e.size() == t.size());
  for (std::size_t i = 0; i < e.size(); ++i) {
    REQUIRE(e[i][0] == t[i][0]);
    const double dn = (e[i][1] - t[i][1]) * kEarthRadius;
    const double de = (e[i][2] - t[i][2]) * kEarthRadius * std::cos(t[i][1]);
    const double du = e[i][3] - t[i][3];
    r.max_position = std::max(r.max_position, std::sqrt(dn * dn + de * de + du * du));
    double dv = 0.0, dq = 0.0;
    for (int k = 4; k < 7; ++k) dv += (e[i][k] - t[i][k]) * (e[i][k] - t[i][k]);
    const double sign = (e[i][10] * t[i][10] + e[i][11] * t[i][11] + e[i][12] * t[i][12] + e[i][13] * t[i][13]) < 0 ? -1 : 1;
    for (int k = 10; k < 14; ++k) dq = std::max(dq, std::abs(e[i][k] - sign * t[i][k]));
    r.max_velocity = std::max(r.max_velocity, std::sqrt(dv));
    r.max_attitude = std::max(r.max_attitude, 2.0 * dq);
  }
  r.rows = e.size();
  return r;
}

std::string navGraph(const std::string& sim_params, const std::string& nodes, const std::string& connections) {
  return "graph: sd\nnodes:\n  sim: {plugin: sim_ima, params: {" + sim_params + "}}\n" + nodes +
         "  out: {plugin: nav_writer}\nconnections:\n  - sim.truth -> out.nav\n" + connections;
}

// A strapdown node driven by hand (no graph), collecting what it emits.
class Harness : private Output {
 public:
  explicit Harness(const std::string& params) {
    const PluginDescriptor* d = builtinPlugins().find("strapdown");
    REQUIRE(d);
    node_ = d->create_node();
    IssueList issues;
    ctx_.id = "sd";
    ctx_.params = validateParams(d->params, ConfigNode::loadString(params, "test"), {}, "sd", issues);
    REQUIRE(issues.empty());
    ctx_.log = logging::get("sd-harness", "off");
    ctx_.ports = &d->ports;
    node_->configure(ctx_);
    node_->start();
    imu_ = ctx_.inputPort("imu");
  }
  void feed(Timestamp t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
    ImuSample s;
    s.header.t = t;
    s.angular_rate = gyro;
    s.specific_force = accel;
    const Message m(s);
    now_ = t;
    node_->process(Input{imu_, 0, m}, *this);
  }
  std::vector<NavSolution> out;

 private:
  void emit(int, const Message& m, int) override { out.push_back(std::get<NavSolution>(m)); }
  Timestamp now() const override { return now_; }
  std::unique_ptr<Node> node_;
  NodeContext ctx_;
  int imu_ = 0;
  Timestamp now_ = 0;
};

}  // namespace

TEST_CASE("strapdown: error-free data tracks the truth over the 600 s paper flight", "[strapdown]") {
  // The nav library reproduces the generator's truth to ~3e-5 m and ~2e-10
  // rad over 600 s (tests/nav/test_truth_reproduction.cpp). Through the
  // plugins the numbers must stay the same: 1e-3 m / 1e-6 m/s-scale / 1e-8
  // rad bounds fail on a one-sample initialisation lag (30 m/s x 10 ms =
  // 0.3 m), a lost or repeated sample, or calibrated-away precision.
  const auto dir = freshDir("track");
  runGraph(dir, navGraph("imu_count: 1, apply_errors: false, apply_noise: false, gnss_rate_hz: 0",
                         "  sd: {plugin: strapdown}\n", "  - sim.imu[0] -> sd.imu\n  - sim.truth -> sd.init\n  - sd.nav -> out.nav\n"),
           dir);
  const TrackError e = compare(dir / "sd.csv", dir / "truth.csv");
  WARN("error-free 600 s: max position error " << e.max_position << " m, velocity " << e.max_velocity
                                               << " m/s, attitude " << e.max_attitude << " rad over " << e.rows << " rows");
  CHECK(e.rows == 60001);
  CHECK(e.max_position < 1e-3);
  CHECK(e.max_velocity < 1e-4);
  CHECK(e.max_attitude < 1e-8);
}

TEST_CASE("strapdown: the calibration param removes the eq. (1) errors, also for extended arrays", "[strapdown]") {
  const auto dir = freshDir("calib");
  runGraph(dir, navGraph("imu_count: 7, apply_noise: false, duration: 60, gnss_rate_hz: 0",
                         "  raw: {plugin: strapdown, params: {imu_index: 6}}\n"
                         "  cal: {plugin: strapdown, params: {imu_index: 6, calibration: \"builtin:calibration/paper-table1.yaml\"}}\n"
                         "  cal2: {plugin: strapdown, params: {imu_index: 2, calibration: \"builtin:calibration/paper-table1.yaml\"}}\n",
                         "  - sim.imu[6] -> raw.imu\n  - sim.imu[6] -> cal.imu\n  - sim.imu[2] -> cal2.imu\n"
                         "  - sim.truth -> raw.init\n  - sim.truth -> cal.init\n  - sim.truth -> cal2.init\n"
                         "  - raw.nav -> out.nav\n  - cal.nav -> out.nav\n  - cal2.nav -> out.nav\n"),
           dir);
  const TrackError raw = compare(dir / "raw.csv", dir / "truth.csv");
  const TrackError cal = compare(dir / "cal.csv", dir / "truth.csv");
  const TrackError cal2 = compare(dir / "cal2.csv", dir / "truth.csv");
  WARN("60 s, IMU 6 (drawn): raw " << raw.max_position << " m, calibrated " << cal.max_position
                                   << " m; IMU 2 (Table 1) calibrated " << cal2.max_position << " m");
  CHECK(raw.max_position > 10.0);
  CHECK(cal.max_position < 1e-3);
  CHECK(cal2.max_position < 1e-3);
}

TEST_CASE("strapdown: initial state from parameters, and its configuration errors", "[strapdown]") {
  const auto dir = freshDir("initial");
  runGraph(dir, navGraph("imu_count: 1, duration: 1, apply_errors: false, apply_noise: false",
                         "  sd: {plugin: strapdown, params: {initial_llh_deg: [31.29, 121.5, 500], "
                         "initial_velocity: [25.980762113533157, 15, 0], initial_attitude_deg: [60, 0, 0]}}\n",
                         "  - sim.imu[0] -> sd.imu\n  - sd.nav -> out.nav\n"),
           dir);
  const TrackError e = compare(dir / "sd.csv", dir / "truth.csv");
  CHECK(e.rows == 101);
  CHECK(e.max_position < 0.01);  // the same state the paper flight starts in

  auto error = [&](const std::string& params, const std::string& connections) -> std::string {
    try {
      runGraph(dir, navGraph("imu_count: 1, duration: 1", "  sd: {plugin: strapdown, params: {" + params + "}}\n", connections), dir);
    } catch (const std::exception& ex) {
      return ex.what();
    }
    return "no error";
  };
  const std::string partial = error("initial_velocity: [1, 2, 3]", "  - sim.imu[0] -> sd.imu\n");
  CHECK(partial.find("graph.yaml:4:") != std::string::npos);
  CHECK(partial.find("initial_llh_deg") != std::string::npos);
  CHECK(error("initial_llh_deg: [1, 2]", "  - sim.imu[0] -> sd.imu\n").find("needs 3 values") != std::string::npos);
  CHECK(error("", "  - sim.imu[0] -> sd.imu\n").find("never initialised") != std::string::npos);
}

TEST_CASE("strapdown: NaN samples are skipped and counted, the state stays intact", "[strapdown]") {
  const std::string params = "{initial_llh_deg: [31, 121, 50]}";
  const Eigen::Vector3d w(1e-4, 2e-4, 7e-5), f(0.01, -0.02, 9.79);
  const Eigen::Vector3d bad(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  Harness with_nan(params), clean(params);
  for (int k = 0; k < 50; ++k) {
    const Timestamp t = k * 10'000'000LL;
    const bool corrupt = k == 20 || k == 21;
    with_nan.feed(t, corrupt ? bad : w, f);
    if (!corrupt) clean.feed(t, w, f);
  }
  REQUIRE(with_nan.out.size() == 48);
  REQUIRE(clean.out.size() == 48);
  for (std::size_t i = 0; i < 48; ++i) {
    CHECK(with_nan.out[i].header.t == clean.out[i].header.t);
    CHECK(with_nan.out[i].llh == clean.out[i].llh);
    CHECK(with_nan.out[i].vel_enu == clean.out[i].vel_enu);
    CHECK(with_nan.out[i].llh.allFinite());
  }
  CHECK(with_nan.out.back().producer.view() == "sd");
  CHECK(with_nan.out.back().flags == kNavHasAttitude);
}
