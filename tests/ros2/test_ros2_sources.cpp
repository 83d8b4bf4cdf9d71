// The ROS 2 sources end to end: a ROS 2 publisher on Cyclone DDS here (as a
// ROS 2 node on rmw_cyclonedds_cpp would publish) feeds sensor_msgs/Imu and
// sensor_msgs/NavSatFix to an imanav pipeline in another process (ros2_imu,
// ros2_navsatfix -> single_imu_gps), whose solution equals the same data
// replayed from files (csv_replay); bad samples end the run with an error
// naming the topic and the sample.
#include <catch2/catch.hpp>

#include <limits>

#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/io/dataset.hpp"
#include "imanav/ros2/sensor_messages.hpp"
#include "ros2/ros2_source_support.hpp"

using namespace imanav;
using namespace imanav::ros2::test;

namespace {

// Reliable keep_all writers of rt/<ns>/imu and rt/<ns>/fix in this process,
// transient_local: a subscription that discovers them only after the first
// samples were written still gets those (volatile ones would be lost).
dds::QosSpec replayPublisher() {
  dds::QosSpec q = dds::QosSpec::replay();
  q.durability = dds::Durability::TransientLocal;
  return q;
}

class CyclonePublisher {
 public:
  // with_fix: also rt/<ns>/fix; second_imu: also rt/<ns>/imu_b.
  CyclonePublisher(const std::string& ns, bool with_fix, bool second_imu = false)
      : domain_(dds::test::testDomainId(), dds::test::kLoopbackConfig), qos_(replayPublisher()) {
    imu_ = writer(sensor_msgs_msg_dds__Imu__desc, ns + "/imu");
    if (with_fix) fix_ = writer(sensor_msgs_msg_dds__NavSatFix__desc, ns + "/fix");
    if (second_imu) imu_b_ = writer(sensor_msgs_msg_dds__Imu__desc, ns + "/imu_b");
  }
  std::uint32_t domainId() const { return domain_.id(); }

  // Until both writers have a subscriber, at most 60 s.
  bool waitForSubscribers() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (matched(imu_) && (fix_ == 0 || matched(fix_)) && (imu_b_ == 0 || matched(imu_b_))) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  void write(const sensor_msgs_msg_dds__Imu_& m) { dds::checkDds(dds_write(imu_, &m), "write imu"); }
  void writeSecond(const sensor_msgs_msg_dds__Imu_& m) { dds::checkDds(dds_write(imu_b_, &m), "write imu_b"); }
  void write(const sensor_msgs_msg_dds__NavSatFix_& m) { dds::checkDds(dds_write(fix_, &m), "write fix"); }
  // Every sample acknowledged, then the writers go: the streams end.
  void close() {
    for (const dds_entity_t w : {imu_, fix_, imu_b_}) {
      if (w == 0) continue;
      dds::checkDds(dds_wait_for_acks(w, DDS_SECS(30)), "waiting for acknowledgments");
      dds_delete(w);
    }
  }

 private:
  dds_entity_t writer(const dds_topic_descriptor_t& desc, const std::string& topic) {
    const dds_entity_t t = dds::checkDds(
        dds_create_topic(domain_.participant(), &desc, dds::ros2TopicName(topic).c_str(), qos_.get(), nullptr), topic);
    return dds::checkDds(dds_create_writer(domain_.participant(), t, qos_.get(), nullptr), topic);
  }
  static bool matched(dds_entity_t w) {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(w, &st);
    return st.current_count > 0;
  }
  dds::Domain domain_;
  dds::NativeQos qos_;
  dds_entity_t imu_ = 0, fix_ = 0, imu_b_ = 0;
};

void setRunEnvironment(std::uint32_t domain_id) {
  ::setenv("IMANAV_DDS_DOMAIN", std::to_string(domain_id).c_str(), 1);
  ::setenv("IMANAV_DDS_CONFIG", dds::test::kLoopbackConfig.c_str(), 1);
}

sensor_msgs_msg_dds__Imu_ restingImu(Timestamp t) {
  ImuSample s;
  s.header.t = t;
  s.specific_force = {0, 0, 9.79};
  s.angular_rate = {0, 5e-5, 3e-5};
  sensor_msgs_msg_dds__Imu_ m{};
  m.header_.frame_id_ = const_cast<char*>("imu_link");
  ros2::toImu(s, m);
  return m;
}

}  // namespace

TEST_CASE("sources: a pipeline fed by ROS 2 topics equals the file replay of the same data", "[ros2][sources]") {
  const std::string ns = "/imanav_test_src_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-sources-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path dataset = simulateDrive(work);

  // The dataset in time order, through the SDK's conversions, to a
  // pipeline run by `executor`; one extra NavSatFix without a fix
  // (STATUS_NO_FIX) between two fixes, not used.
  std::size_t imus = 0, fixes = 0;
  const fs::path graph = rosGraph(work, ns);
  auto feed = [&](const std::string& executor) {
    CyclonePublisher pub(ns, true);
    setRunEnvironment(pub.domainId());
    dds::test::ChildProcess run(runCommand(graph, work / executor, "--set executor.type=" + executor));
    REQUIRE(run.started());
    REQUIRE(pub.waitForSubscribers());
    io::DatasetImuFileReader imu_file(dataset / "imu_0.csv", 0);
    io::DatasetGnssFileReader gnss_file(dataset / "gnss.csv");
    auto imu = imu_file.next();
    auto gnss = gnss_file.next();
    sensor_msgs_msg_dds__Imu_ imu_msg{};
    imu_msg.header_.frame_id_ = const_cast<char*>("imu_link");
    sensor_msgs_msg_dds__NavSatFix_ fix_msg{};
    fix_msg.header_.frame_id_ = const_cast<char*>("gnss");
    imus = fixes = 0;
    bool no_fix_sent = false;
    while (imu || gnss) {
      if (imu && (!gnss || imu->t <= gnss->t)) {
        ImuSample s;
        s.header.t = imu->t;
        s.angular_rate = imu->gyro;
        s.specific_force = imu->accel;
        ros2::toImu(s, imu_msg);
        pub.write(imu_msg);
        ++imus;
        imu = imu_file.next();
      } else {
        GnssFix g;
        g.header.t = gnss->t;
        g.llh = gnss->llh;
        g.pos_std_enu = gnss->pos_std_enu;
        g.valid = gnss->valid;
        ros2::toNavSatFix(g, fix_msg);
        pub.write(fix_msg);
        ++fixes;
        if (!no_fix_sent && gnss->t >= fromSeconds(40)) {
          g.header.t = gnss->t + fromSeconds(0.5);
          g.valid = false;
          g.llh.setConstant(std::numeric_limits<double>::quiet_NaN());  // no fix: not checked, not used
          ros2::toNavSatFix(g, fix_msg);
          pub.write(fix_msg);
          no_fix_sent = true;
        }
        gnss = gnss_file.next();
      }
    }
    REQUIRE(no_fix_sent);
    pub.close();
    const auto rc = run.wait(std::chrono::seconds(300));
    INFO(readText(work / (executor + ".log")));
    REQUIRE(rc == 0);
  };
  feed("deterministic");
  feed("threaded");

  dds::test::ChildProcess replay(runCommand(fileGraph(work, dataset), work / "files"));
  REQUIRE(replay.wait(std::chrono::seconds(300)) == 0);

  for (const char* executor : {"deterministic", "threaded"}) {
    const std::string log = readText(work / (std::string(executor) + ".log"));
    CHECK_THAT(log, Catch::Contains(ns + "/imu: stream ended after " + std::to_string(imus) +
                                    " samples: every publisher has gone"));
    CHECK_THAT(log, Catch::Contains(std::to_string(fixes + 1) + " fixes received, " + std::to_string(fixes) +
                                    " used, 1 without a fix (STATUS_NO_FIX) not used"));
  }
  // The threaded executor orders the sources by their watermarks: the same bytes.
  CHECK(readText(work / "threaded" / "ins.csv") == readText(work / "deterministic" / "ins.csv"));
  const SolutionDifference d = compareSolutions(work / "files" / "ins.csv", work / "deterministic" / "ins.csv");
  std::printf("ros2 sources (Cyclone DDS publisher): %zu IMU samples, %zu fixes; %zu solutions, %zu bit-identical to "
              "the file replay; largest differences %.3g m, %.3g m/s, %.3g rad\n",
              imus, fixes, d.rows, d.identical_rows, d.position_m, d.velocity_m_s, d.attitude_rad);
  CHECK(d.rows == imus - 1);  // a solution per IMU sample after the first (the one that primes)
  // Only the latitude/longitude of the fixes may differ, by an ulp (rad ->
  // deg -> rad): ~1e-16 rad, 1e-9 m; the filter carries that along.
  CHECK(d.position_m < 1e-6);
  CHECK(d.velocity_m_s < 1e-8);
  CHECK(d.attitude_rad < 1e-9);
  fs::remove_all(work);
}

TEST_CASE("sources: a NaN or an out-of-order stamp ends the run naming the topic and the sample", "[ros2][sources]") {
  const std::string ns = "/imanav_test_bad_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-sources-bad-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path graph = work / "graph.yaml";
  std::ofstream(graph) << "graph: ros2-bad\nnodes:\n"
                       << "  imu: {plugin: ros2_imu, params: {topics: [" << ns
                       << "/imu], qos: default, durability: transient_local}}\n"
                       << "  ins: {plugin: strapdown, params: {initial_llh_deg: [30, 114, 20]}}\n"
                       << "  out: {plugin: nav_writer}\n"
                       << "connections:\n  - imu.imu[0] -> ins.imu\n  - ins.nav -> out.nav\n";
  struct Case {
    const char* what;
    int bad_index;
    std::string expected;
  };
  const Case cases[] = {
      {"NaN", 2, ns + "/imu sample 2 (stamp 0.020000000 s): angular_velocity is not finite"},
      {"order", 3, ns + "/imu sample 3 (stamp 0.015000000 s): its time 0.015000000 s is not after the previous "
                        "sample's 0.020000000 s"},
  };
  for (const Case& c : cases) {
    SECTION(c.what) {
      CyclonePublisher pub(ns, false);
      setRunEnvironment(pub.domainId());
      dds::test::ChildProcess run(runCommand(graph, work / c.what));
      REQUIRE(run.started());
      REQUIRE(pub.waitForSubscribers());
      for (int i = 0; i < 6; ++i) {
        const bool bad = i == c.bad_index;
        auto m = restingImu(bad && std::string(c.what) == "order" ? fromSeconds(0.015) : fromSeconds(0.01 * i));
        if (bad && std::string(c.what) == "NaN") m.angular_velocity_.y_ = std::numeric_limits<double>::quiet_NaN();
        pub.write(m);
      }
      pub.close();
      const auto rc = run.wait(std::chrono::seconds(120));
      const std::string log = readText(work / (std::string(c.what) + ".log"));
      INFO(log);
      CHECK(rc == 1);
      CHECK_THAT(log, Catch::Contains("node 'imu': " + c.expected));
    }
  }
  fs::remove_all(work);
}

TEST_CASE("sources: a stream also ends after expected_samples or idle_timeout, and no publisher is an error",
          "[ros2][sources]") {
  const std::string ns = "/imanav_test_end_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-sources-end-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  auto graph = [&](const std::string& name, const std::string& params) {
    const fs::path file = work / (name + ".yaml");
    std::ofstream(file) << "graph: ros2-end\nnodes:\n"
                        << "  imu: {plugin: ros2_imu, params: {topics: [" << ns
                        << "/imu], qos: default, durability: transient_local, " << params
                        << "}}\n"
                        << "  ins: {plugin: strapdown, params: {initial_llh_deg: [30, 114, 20]}}\n"
                        << "  out: {plugin: nav_writer}\n"
                        << "connections:\n  - imu.imu[0] -> ins.imu\n  - ins.nav -> out.nav\n";
    return file;
  };
  SECTION("expected_samples and idle_timeout, while the publisher stays") {
    struct Case {
      std::string name, params, reason;
      std::size_t rows;
    };
    const Case cases[] = {{"expected", "expected_samples: 7", "expected_samples (7) received", 7},
                          {"idle", "idle_timeout: 0.5 s", "no sample for idle_timeout (0.5 s)", 12}};
    for (const Case& c : cases) {
      CyclonePublisher pub(ns, false);
      setRunEnvironment(pub.domainId());
      dds::test::ChildProcess run(runCommand(graph(c.name, c.params), work / c.name));
      REQUIRE(run.started());
      REQUIRE(pub.waitForSubscribers());
      for (int i = 0; i < 12; ++i) pub.write(restingImu(fromSeconds(0.01 * i)));
      const auto rc = run.wait(std::chrono::seconds(120));  // the writer is still there
      const std::string log = readText(work / (c.name + ".log"));
      INFO(log);
      REQUIRE(rc == 0);
      CHECK_THAT(log, Catch::Contains(ns + "/imu: stream ended after " + std::to_string(c.rows) + " samples: " + c.reason));
      CHECK(readNavCsv(work / c.name / "ins.csv").size() == c.rows);  // the priming sample has a solution too
      pub.close();
    }
  }
  SECTION("no publisher within wait_for_publisher") {
    setRunEnvironment(dds::test::testDomainId());
    dds::test::ChildProcess run(runCommand(graph("alone", "wait_for_publisher: 0.5 s"), work / "alone"));
    REQUIRE(run.started());
    const auto rc = run.wait(std::chrono::seconds(120));
    const std::string log = readText(work / "alone.log");
    INFO(log);
    CHECK(rc == 1);
    CHECK_THAT(log, Catch::Contains("no publisher on " + ns + "/imu (DDS topic rt" + ns + "/imu) within 0.5 s"));
  }
  fs::remove_all(work);
}

TEST_CASE("sources: the topics of an IMU array are merged in timestamp order onto imu[k]", "[ros2][sources]") {
  // Two IMUs on two topics, the second one's samples all published before
  // the first one's: the dataset written from imu[0] and imu[1] holds each
  // topic's values (exactly, RFU) at their own times.
  const std::string ns = "/imanav_test_array_" + std::to_string(::getpid());
  const fs::path work = fs::path(IMANAV_BINARY_DIR) / ("ros2-sources-array-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path graph = work / "array.yaml";
  std::ofstream(graph) << "graph: ros2-array\nnodes:\n"
                       << "  imu: {plugin: ros2_imu, params: {topics: [" << ns << "/imu, " << ns
                       << "/imu_b], qos: default, durability: transient_local}}\n"
                       << "  rec: {plugin: dataset_writer, params: {imu_rate_hz: 100}}\n"
                       << "connections:\n  - imu.imu -> rec.imu\n";
  CyclonePublisher pub(ns, false, true);
  setRunEnvironment(pub.domainId());
  dds::test::ChildProcess run(runCommand(graph, work / "array"));
  REQUIRE(run.started());
  REQUIRE(pub.waitForSubscribers());
  auto sample = [](int imu, int k) {
    ImuSample s;
    s.header.t = fromSeconds(0.01 * k);
    s.angular_rate = {0.001 * k, -0.002 * imu, 0.3};
    s.specific_force = {0.1 * imu, 0.01 * k, 9.8};
    return s;
  };
  sensor_msgs_msg_dds__Imu_ m{};
  m.header_.frame_id_ = const_cast<char*>("imu_link");
  for (int k = 0; k < 50; ++k) ros2::toImu(sample(1, k), m), pub.writeSecond(m);
  for (int k = 0; k < 50; ++k) ros2::toImu(sample(0, k), m), pub.write(m);
  pub.close();
  const auto rc = run.wait(std::chrono::seconds(120));
  INFO(readText(work / "array.log"));
  REQUIRE(rc == 0);
  for (int imu = 0; imu < 2; ++imu) {
    io::DatasetImuFileReader file(work / "array" / "dataset" / ("imu_" + std::to_string(imu) + ".csv"), imu);
    int k = 0;
    while (const auto r = file.next()) {
      const ImuSample expected = sample(imu, k);
      INFO("IMU " << imu << " sample " << k);
      REQUIRE(r->t == expected.header.t);
      CHECK(r->gyro == expected.angular_rate);
      CHECK(r->accel == expected.specific_force);
      ++k;
    }
    CHECK(k == 50);
  }
  fs::remove_all(work);
}
