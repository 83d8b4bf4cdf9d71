// Interoperability with eProsima Fast DDS 2.9, the middleware of ROS 2's
// rmw_fastrtps_cpp (docs/ros2.md, "Fast DDS interop"): the Fast DDS peer
// (ros2_fastdds_peer, types hand-written over Fast CDR, UDPv4 on 127.0.0.1
// only) in one process, an imanav pipeline on Cyclone DDS in another.
//   a. the peer subscribes to ros2_publisher's Odometry and NavSatFix: every
//      solution arrives, equal to the run's CSV;
//   b. the peer publishes a dataset as Imu and NavSatFix: the pipeline fed
//      by ros2_imu and ros2_navsatfix gives the solution of the file replay.
// a builds the peer's participant in code, b from the XML profile
// configs/dds/fastdds-loopback.xml (for ROS 2's rmw_fastrtps_cpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "imanav/nav/local_frame.hpp"
#include "imanav/ros2/nav_messages.hpp"
#include "ros2/ros2_source_support.hpp"

using namespace imanav;
using namespace imanav::ros2::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  return cells;
}

void setRunEnvironment(std::uint32_t domain_id) {
  ::setenv("IMANAV_DDS_DOMAIN", std::to_string(domain_id).c_str(), 1);
  ::setenv("IMANAV_DDS_CONFIG", dds::test::kLoopbackConfig.c_str(), 1);
}

}  // namespace

TEST_CASE("Fast DDS: a Fast DDS subscriber receives imanav's Odometry and NavSatFix, equal to the run's CSV",
          "[ros2][fastdds]") {
  const std::uint32_t domain_id = dds::test::testDomainId();
  const std::string ns = "/imanav_test_fastdds_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-fastdds-sub-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path graph = work / "graph.yaml";
  std::ofstream(graph) << "include: " << IMANAV_SOURCE_DIR << "/configs/demo/free-inertial.yaml\n"
                       << "nodes:\n  ros2:\n    plugin: ros2_publisher\n    params:\n"
                       << "      producer: calibrated_0\n      wait_for_subscribers: 60 s\n      depth: 0\n"
                       << "      odometry_topic: " << ns << "/odometry\n      fix_topic: " << ns << "/fix\n"
                       << "connections:\n  - calibrated_0.nav -> ros2.nav\n";
  setRunEnvironment(domain_id);
  const fs::path received = work / "received.csv";
  dds::test::ChildProcess peer({"/bin/sh", "-c",
                                std::string(IMANAV_FASTDDS_PEER) + " subscribe --domain " + std::to_string(domain_id) +
                                    " --odometry " + ns + "/odometry --fix " + ns + "/fix --out " + received.string() +
                                    " > " + (work / "peer.log").string() + " 2>&1"});
  dds::test::ChildProcess run({IMANAV_BINARY_DIR "/bin/imanav", "run", graph.string(), "--out", (work / "out").string(),
                               "--log-level", "warn", "--set", "nodes.sim.params.duration=5"});
  REQUIRE(peer.started());
  REQUIRE(run.started());
  REQUIRE(run.wait(std::chrono::seconds(300)) == 0);
  const auto peer_rc = peer.wait(std::chrono::seconds(120));
  INFO(readText(work / "peer.log"));
  REQUIRE(peer_rc == 0);

  const auto rows = readNavCsv(work / "out" / "calibrated_0.csv");
  REQUIRE(rows.size() >= 100);
  std::vector<std::vector<std::string>> odom, fix;
  std::ifstream in(received);
  for (std::string line; std::getline(in, line);) {
    auto cells = split(line);
    (cells[0] == "odom" ? odom : fix).push_back(std::move(cells));
  }
  REQUIRE(odom.size() == rows.size());
  REQUIRE(fix.size() == rows.size());
  const nav::LocalFrame map(Eigen::Vector3d(rows.front().v[0], rows.front().v[1], rows.front().v[2]));
  double worst_p = 0, worst_v = 0, worst_q = 0, worst_deg = 0, worst_h = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("solution " << i);
    const auto& r = rows[i].v;
    const auto& o = odom[i];
    const auto& f = fix[i];
    REQUIRE(o.size() == 15);
    REQUIRE(f.size() == 12);
    const Timestamp t_o = std::stoll(o[1]) * 1'000'000'000 + std::stoll(o[2]);
    const Timestamp t_f = std::stoll(f[1]) * 1'000'000'000 + std::stoll(f[2]);
    REQUIRE(t_o == rows[i].t);
    REQUIRE(t_f == rows[i].t);
    CHECK(o[3] == "map");
    CHECK(o[4] == "base_link");
    CHECK(f[4] == "0");  // STATUS_FIX
    const Eigen::Vector3d llh(r[0], r[1], r[2]), vel(r[3], r[4], r[5]);
    const Eigen::Vector3d p(std::stod(o[5]), std::stod(o[6]), std::stod(o[7]));
    const Eigen::Quaterniond q(std::stod(o[11]), std::stod(o[8]), std::stod(o[9]), std::stod(o[10]));
    const Eigen::Vector3d v(std::stod(o[12]), std::stod(o[13]), std::stod(o[14]));
    const Eigen::Matrix3d c_nb = Eigen::Quaterniond(r[9], r[10], r[11], r[12]).normalized().toRotationMatrix();
    worst_p = std::max(worst_p, (p - map.toEnu(llh)).norm());
    worst_v = std::max(worst_v, (v - ros2::fluToRfu().transpose() * c_nb.transpose() * vel).norm());
    worst_q = std::max(worst_q, q.angularDistance(Eigen::Quaterniond(c_nb * ros2::fluToRfu())));
    worst_deg = std::max({worst_deg, std::abs(std::stod(f[5]) - r[0] * 180 / kPi), std::abs(std::stod(f[6]) - r[1] * 180 / kPi)});
    worst_h = std::max(worst_h, std::abs(std::stod(f[7]) - r[2]));
  }
  std::printf("ros2 Fast DDS subscriber: %zu solutions received; largest differences from the CSV: position %.3g m, "
              "velocity %.3g m/s, attitude %.3g rad, lat/lon %.3g deg, height %.3g m\n",
              rows.size(), worst_p, worst_v, worst_q, worst_deg, worst_h);
  CHECK(worst_p < 1e-6);     // m
  CHECK(worst_v < 1e-9);     // m/s
  CHECK(worst_q < 1e-9);     // rad
  CHECK(worst_deg < 1e-12);  // deg
  CHECK(worst_h == 0);       // the height passes as it is
  fs::remove_all(work);
}

TEST_CASE("Fast DDS: a pipeline fed by a Fast DDS publisher equals the file replay of the same data",
          "[ros2][fastdds]") {
  const std::uint32_t domain_id = dds::test::testDomainId();
  const std::string ns = "/imanav_test_fastdds_pub_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-fastdds-pub-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path dataset = simulateDrive(work);
  setRunEnvironment(domain_id);
  dds::test::ChildProcess run(runCommand(rosGraph(work, ns), work / "ros2"));
  dds::test::ChildProcess peer({"/bin/sh", "-c",
                                std::string(IMANAV_FASTDDS_PEER) + " publish --domain " + std::to_string(domain_id) +
                                    " --dataset " + dataset.string() + " --imu " + ns + "/imu --fix " + ns + "/fix" +
                                    " --profile " + IMANAV_SOURCE_DIR + "/configs/dds/fastdds-loopback.xml > " +
                                    (work / "peer.log").string() + " 2>&1"});
  REQUIRE(run.started());
  REQUIRE(peer.started());
  const auto peer_rc = peer.wait(std::chrono::seconds(300));
  const auto rc = run.wait(std::chrono::seconds(300));
  INFO(readText(work / "peer.log"));
  INFO(readText(work / "ros2.log"));
  REQUIRE(peer_rc == 0);
  REQUIRE(rc == 0);
  dds::test::ChildProcess replay(runCommand(fileGraph(work, dataset), work / "files"));
  REQUIRE(replay.wait(std::chrono::seconds(300)) == 0);

  const std::string peer_log = readText(work / "peer.log");
  CHECK_THAT(peer_log, Catch::Contains("published 6001 sensor_msgs/Imu and 61 sensor_msgs/NavSatFix"));
  const SolutionDifference d = compareSolutions(work / "files" / "ins.csv", work / "ros2" / "ins.csv");
  std::printf("ros2 Fast DDS publisher: %zu solutions, %zu bit-identical to the file replay; largest differences "
              "%.3g m, %.3g m/s, %.3g rad\n",
              d.rows, d.identical_rows, d.position_m, d.velocity_m_s, d.attitude_rad);
  CHECK(d.rows == 6000);  // a solution per IMU sample after the first (the one that primes)
  // As with the Cyclone publisher: the IMU values and stamps arrive exactly,
  // latitude and longitude within an ulp (rad -> deg -> rad).
  CHECK(d.position_m < 1e-6);
  CHECK(d.velocity_m_s < 1e-8);
  CHECK(d.attitude_rad < 1e-9);
  fs::remove_all(work);
}
