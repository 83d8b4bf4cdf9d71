// End to end: an imanav pipeline with a ros2_publisher node, in its own
// process, publishes ROS 2 Odometry and NavSatFix on rt/ topics; a Cyclone
// DDS reader here (as a ROS 2 node on rmw_cyclonedds_cpp would) receives
// every solution, and its values equal the pipeline's own CSV of the run.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "dds/dds_test_support.hpp"
#include "diagnostic_msgs/msg/DiagnosticArray_.h"
#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/ros2/nav_messages.hpp"

using namespace imanav;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Row {
  Timestamp t;
  Eigen::Vector3d llh, vel;
  Eigen::Quaterniond q;
};

// nav_writer's CSV: t_s,lat_rad,lon_rad,h_m,vE,vN,vU,roll,pitch,yaw,qw,qx,qy,qz,flags,imus_used
std::vector<Row> readCsv(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string line;
  std::getline(in, line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::stod(cell));
    REQUIRE(v.size() == 16);
    rows.push_back({static_cast<Timestamp>(std::llround(v[0] * 1e9)), {v[1], v[2], v[3]}, {v[4], v[5], v[6]},
                    Eigen::Quaterniond(v[10], v[11], v[12], v[13])});
  }
  return rows;
}

struct Odom {
  Timestamp t;
  Eigen::Vector3d p, v;
  Eigen::Quaterniond q;
  std::string frame, child;
};
struct Fix {
  Timestamp t;
  double lat, lon, alt;
};

Timestamp stampOf(const builtin_interfaces_msg_dds__Time_& s) {
  return static_cast<Timestamp>(s.sec_) * 1'000'000'000 + s.nanosec_;
}

// Takes every sample waiting on `reader` into `out` (loaned samples).
template <class Msg, class Out, class Convert>
void takeAll(dds_entity_t reader, std::vector<Out>& out, Convert convert) {
  void* samples[64] = {nullptr};
  dds_sample_info_t infos[64];
  for (;;) {
    const dds_return_t n = dds::checkDds(dds_take(reader, samples, infos, 64, 64), "take");
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) out.push_back(convert(*static_cast<const Msg*>(samples[i])));
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n < 64) return;
  }
}

}  // namespace

TEST_CASE("ros2_publisher: a ROS 2 subscriber receives every solution, equal to the run's CSV", "[ros2][publisher]") {
  const std::uint32_t domain_id = dds::test::testDomainId();
  const std::string ns = "/imanav_test_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-publisher-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path graph = work / "graph.yaml";
  // depth 0 (keep_all): the run writes its 501 solutions in a burst; with
  // ROS 2's keep_last 10 a datagram lost on a loaded machine, or samples
  // sent before this reader knew the writer, could no longer be resent.
  std::ofstream(graph) << "include: " << IMANAV_SOURCE_DIR << "/configs/demo/free-inertial.yaml\n"
                       << "nodes:\n  ros2:\n    plugin: ros2_publisher\n    params:\n"
                       << "      producer: calibrated_0\n      wait_for_subscribers: 30 s\n      depth: 0\n"
                       << "      odometry_topic: " << ns << "/odometry\n      fix_topic: " << ns << "/fix\n"
                       << "connections:\n  - calibrated_0.nav -> ros2.nav\n";

  // The subscriber: ROS 2's default QoS on the reader side keeps 10; keep
  // all here so that nothing is lost while the test reads.
  dds::Domain domain(domain_id, dds::test::kLoopbackConfig);
  const dds::NativeQos qos(dds::QosSpec::replay());
  const dds_entity_t p = domain.participant();
  const dds_entity_t odom_topic = dds::checkDds(
      dds_create_topic(p, &nav_msgs_msg_dds__Odometry__desc, dds::ros2TopicName(ns + "/odometry").c_str(), qos.get(),
                       nullptr),
      "odometry topic");
  const dds_entity_t fix_topic = dds::checkDds(
      dds_create_topic(p, &sensor_msgs_msg_dds__NavSatFix__desc, dds::ros2TopicName(ns + "/fix").c_str(), qos.get(),
                       nullptr),
      "fix topic");
  const dds_entity_t odom_reader = dds::checkDds(dds_create_reader(p, odom_topic, qos.get(), nullptr), "reader");
  const dds_entity_t fix_reader = dds::checkDds(dds_create_reader(p, fix_topic, qos.get(), nullptr), "reader");

  ::setenv("IMANAV_DDS_DOMAIN", std::to_string(domain_id).c_str(), 1);
  ::setenv("IMANAV_DDS_CONFIG", dds::test::kLoopbackConfig.c_str(), 1);
  dds::test::ChildProcess run({IMANAV_BINARY_DIR "/bin/imanav", "run", graph.string(), "--out", (work / "out").string(),
                               "--log-level", "warn", "--set", "nodes.sim.params.duration=5"});
  REQUIRE(run.started());
  std::vector<Odom> odom;
  std::vector<Fix> fix;
  std::optional<int> rc;
  std::vector<Row> rows;
  // Until the run has ended and every solution of its CSV has arrived: a
  // sample acknowledged to the writer may still be on its way into the
  // reader's history when the run exits.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (!rc) {
      rc = run.wait(std::chrono::milliseconds(20));
      if (rc) rows = readCsv(work / "out" / "calibrated_0.csv");
    } else if (odom.size() >= rows.size() && fix.size() >= rows.size()) {
      break;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    takeAll<nav_msgs_msg_dds__Odometry_>(odom_reader, odom, [](const nav_msgs_msg_dds__Odometry_& m) {
      const auto& pp = m.pose_.pose_.position_;
      const auto& q = m.pose_.pose_.orientation_;
      const auto& v = m.twist_.twist_.linear_;
      return Odom{stampOf(m.header_.stamp_), {pp.x_, pp.y_, pp.z_}, {v.x_, v.y_, v.z_},
                  Eigen::Quaterniond(q.w_, q.x_, q.y_, q.z_), m.header_.frame_id_, m.child_frame_id_};
    });
    takeAll<sensor_msgs_msg_dds__NavSatFix_>(fix_reader, fix, [](const sensor_msgs_msg_dds__NavSatFix_& m) {
      return Fix{stampOf(m.header_.stamp_), m.latitude_, m.longitude_, m.altitude_};
    });
  }
  REQUIRE(rc == 0);
  REQUIRE(rows.size() >= 100);
  REQUIRE(odom.size() == rows.size());
  REQUIRE(fix.size() == rows.size());
  const nav::LocalFrame map(rows.front().llh);
  double worst_p = 0, worst_v = 0, worst_q = 0, worst_deg = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    INFO("solution " << i);
    REQUIRE(odom[i].t == r.t);
    REQUIRE(fix[i].t == r.t);
    CHECK(odom[i].frame == "map");
    CHECK(odom[i].child == "base_link");
    worst_p = std::max(worst_p, (odom[i].p - map.toEnu(r.llh)).norm());
    const Eigen::Matrix3d c_nb = r.q.normalized().toRotationMatrix();
    worst_v = std::max(worst_v, (odom[i].v - ros2::fluToRfu().transpose() * c_nb.transpose() * r.vel).norm());
    worst_q = std::max(worst_q, odom[i].q.angularDistance(Eigen::Quaterniond(c_nb * ros2::fluToRfu())));
    worst_deg = std::max({worst_deg, std::abs(fix[i].lat - r.llh.x() * 180 / kPi),
                          std::abs(fix[i].lon - r.llh.y() * 180 / kPi)});
    CHECK(fix[i].alt == r.llh.z());
  }
  std::printf("ros2_publisher: %zu solutions received; largest differences from the CSV: position %.3g m, "
              "velocity %.3g m/s, attitude %.3g rad, lat/lon %.3g deg\n",
              rows.size(), worst_p, worst_v, worst_q, worst_deg);
  CHECK(worst_p < 1e-6);     // m
  CHECK(worst_v < 1e-9);     // m/s
  CHECK(worst_q < 1e-9);     // rad
  CHECK(worst_deg < 1e-12);  // deg
  fs::remove_all(work);
}

TEST_CASE("ros2_publisher: an excluded IMU reaches a ROS 2 subscriber as a diagnostic", "[ros2][publisher]") {
  // sim_ima's fault injection: a 0.5 deg/s gyro bias step on IMU 3 at 4 s;
  // the engine excludes it and reports the decision on `health`.
  const std::uint32_t domain_id = dds::test::testDomainId();
  const std::string ns = "/imanav_test_diag_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-diagnostics-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path graph = work / "graph.yaml";
  std::ofstream(graph) << "include: " << IMANAV_SOURCE_DIR << "/configs/paper/three_layer_engine.yaml\n"
                       << "nodes:\n  ros2:\n    plugin: ros2_publisher\n    params:\n"
                       << "      wait_for_subscribers: 30 s\n"
                       << "      odometry_topic: " << ns << "/odometry\n      fix_topic: " << ns << "/fix\n"
                       << "      diagnostics_topic: " << ns << "/diagnostics\n"
                       << "connections:\n  - three_layer.nav -> ros2.nav\n  - three_layer.health -> ros2.health\n";

  dds::Domain domain(domain_id, dds::test::kLoopbackConfig);
  const dds::NativeQos qos(dds::QosSpec::replay());
  const dds_entity_t p = domain.participant();
  std::vector<dds_entity_t> readers;
  const std::pair<const dds_topic_descriptor_t*, std::string> topics[] = {
      {&nav_msgs_msg_dds__Odometry__desc, ns + "/odometry"},
      {&sensor_msgs_msg_dds__NavSatFix__desc, ns + "/fix"},
      {&diagnostic_msgs_msg_dds__DiagnosticArray__desc, ns + "/diagnostics"}};
  for (const auto& [desc, name] : topics) {
    const dds_entity_t topic =
        dds::checkDds(dds_create_topic(p, desc, dds::ros2TopicName(name).c_str(), qos.get(), nullptr), name);
    readers.push_back(dds::checkDds(dds_create_reader(p, topic, qos.get(), nullptr), name));
  }

  ::setenv("IMANAV_DDS_DOMAIN", std::to_string(domain_id).c_str(), 1);
  ::setenv("IMANAV_DDS_CONFIG", dds::test::kLoopbackConfig.c_str(), 1);
  dds::test::ChildProcess run({IMANAV_BINARY_DIR "/bin/imanav", "run", graph.string(), "--out", (work / "out").string(),
                               "--log-level", "error", "--set", "nodes.sim.params.duration=8", "--set",
                               "nodes.sim.params.fault_imu=3", "--set", "nodes.sim.params.fault_time=4", "--set",
                               "nodes.sim.params.fault_gyro_bias=[0.00872665, 0, 0]"});
  REQUIRE(run.started());
  struct Diag {
    Timestamp t;
    int level;
    std::string name, message, imus_used;
  };
  std::vector<Diag> diags;
  std::vector<int> ignored;
  std::optional<int> rc;
  // Until the run has ended and a diagnostic has arrived (it may still be
  // on its way into the reader's history when the run exits), or 120 s.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while ((!rc || diags.empty()) && std::chrono::steady_clock::now() < deadline) {
    if (!rc) rc = run.wait(std::chrono::milliseconds(20));
    else std::this_thread::sleep_for(std::chrono::milliseconds(20));
    takeAll<diagnostic_msgs_msg_dds__DiagnosticArray_>(readers[2], diags, [](const diagnostic_msgs_msg_dds__DiagnosticArray_& m) {
      REQUIRE(m.status_._length == 1);
      const auto& s = m.status_._buffer[0];
      REQUIRE(s.values_._length == 2);
      return Diag{stampOf(m.header_.stamp_), s.level_, s.name_, s.message_, s.values_._buffer[0].value_};
    });
    takeAll<nav_msgs_msg_dds__Odometry_>(readers[0], ignored, [](const auto&) { return 0; });  // not checked here
    takeAll<sensor_msgs_msg_dds__NavSatFix_>(readers[1], ignored, [](const auto&) { return 0; });
  }
  REQUIRE(rc == 0);
  REQUIRE(!diags.empty());
  std::printf("ros2_publisher: %zu diagnostics, the first at %.3f s: [%d] %s: %s\n", diags.size(),
              toSeconds(diags.front().t), diags.front().level, diags.front().name.c_str(),
              diags.front().message.c_str());
  const Diag& first = diags.front();
  CHECK(first.t >= fromSeconds(4.0));
  CHECK(first.t < fromSeconds(5.0));
  CHECK(first.name == "imanav/three_layer");
  CHECK(first.level >= 1);  // WARN or ERROR
  CHECK(first.imus_used == "4");
  CHECK_FALSE(first.message.empty());
  fs::remove_all(work);
}
