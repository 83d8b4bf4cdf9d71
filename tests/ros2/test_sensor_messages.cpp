// ROS 2 sensor messages as imanav's and back (imanav/ros2/sensor_messages.hpp):
// FLU <-> RFU exactly, degrees <-> radians within an ulp, the covariance's
// diagonal as 1-sigma exactly, stamps as data time; bad samples named.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "imanav/ros2/nav_messages.hpp"
#include "imanav/ros2/sensor_messages.hpp"
#include "imanav/ros2/source_node.hpp"
#include "alloc_counter.hpp"

using namespace imanav;

namespace {

constexpr double kPi = 3.14159265358979323846;

sensor_msgs_msg_dds__Imu_ imuMessage(const Eigen::Vector3d& w_flu, const Eigen::Vector3d& f_flu) {
  sensor_msgs_msg_dds__Imu_ m{};
  m.header_.stamp_ = {3, 250'000'000};
  m.angular_velocity_ = {w_flu.x(), w_flu.y(), w_flu.z()};
  m.linear_acceleration_ = {f_flu.x(), f_flu.y(), f_flu.z()};
  return m;
}

sensor_msgs_msg_dds__NavSatFix_ fixMessage() {
  sensor_msgs_msg_dds__NavSatFix_ m{};
  m.header_.stamp_ = {7, 5};
  m.status_.status_ = sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_FIX_;
  m.latitude_ = 30.5;
  m.longitude_ = -114.25;
  m.altitude_ = 42.0;
  m.position_covariance_[0] = 4.0;
  m.position_covariance_[4] = 9.0;
  m.position_covariance_[8] = 16.0;
  m.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_DIAGONAL_KNOWN_;
  return m;
}

}  // namespace

TEST_CASE("a ROS 2 Imu sample becomes RFU rates, and back, exactly", "[ros2][sensors]") {
  // A body at rest, level, nose along ROS's x: gravity reads +g up; a turn
  // to the left (counter-clockwise seen from above) is +z in both frames.
  const auto m = imuMessage({0.1, -0.2, 0.3}, {1.5, 0.0, 9.81});
  REQUIRE(ros2::imuProblem(m).empty());
  const ImuSample s = ros2::fromImu(m, ros2::fromRos2Time(m.header_.stamp_), 2);
  CHECK(s.header.t == 3'250'000'000);
  CHECK(s.imu_index == 2);
  // Forward (ROS x) is imanav y, left (ROS y) is imanav -x.
  CHECK(s.specific_force == Eigen::Vector3d(0.0, 1.5, 9.81));
  CHECK(s.angular_rate == Eigen::Vector3d(0.2, 0.1, 0.3));
  CHECK(s.angular_rate == ros2::fluToRfu() * Eigen::Vector3d(0.1, -0.2, 0.3));

  // Back: every value bit for bit, stamps included, for arbitrary doubles.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-50, 50);
  for (int i = 0; i < 10000; ++i) {
    ImuSample in;
    in.header.t = static_cast<Timestamp>(rng() % 2'000'000'000'000'000'000ull);  // int32 sec
    in.angular_rate = {u(rng), u(rng), u(rng)};
    in.specific_force = {u(rng), u(rng), u(rng)};
    sensor_msgs_msg_dds__Imu_ msg{};
    ros2::toImu(in, msg);
    REQUIRE(ros2::imuProblem(msg).empty());
    CHECK(msg.orientation_covariance_[0] == -1.0);  // no orientation
    const ImuSample out = ros2::fromImu(msg, ros2::fromRos2Time(msg.header_.stamp_), 0);
    REQUIRE(out.header.t == in.header.t);
    REQUIRE(out.angular_rate == in.angular_rate);
    REQUIRE(out.specific_force == in.specific_force);
  }
}

TEST_CASE("an unusable ROS 2 Imu sample is named", "[ros2][sensors]") {
  auto m = imuMessage({0, 0, 0}, {0, 0, 9.8});
  m.angular_velocity_.y_ = std::numeric_limits<double>::quiet_NaN();
  CHECK(ros2::imuProblem(m) == "angular_velocity is not finite");
  m = imuMessage({0, 0, 0}, {0, 0, std::numeric_limits<double>::infinity()});
  CHECK(ros2::imuProblem(m) == "linear_acceleration is not finite");
  m = imuMessage({0, 0, 0}, {0, 0, 9.8});
  m.angular_velocity_covariance_[0] = -1;
  CHECK_THAT(ros2::imuProblem(m), Catch::Contains("provides no angular velocity"));
  m = imuMessage({0, 0, 0}, {0, 0, 9.8});
  m.header_.stamp_.nanosec_ = 1'000'000'000;
  CHECK_THAT(ros2::imuProblem(m), Catch::Contains("nanosec 1000000000 is not below 1e9"));
}

TEST_CASE("a ROS 2 NavSatFix becomes a GNSS fix in radians with its sigmas, and back", "[ros2][sensors]") {
  const auto m = fixMessage();
  REQUIRE(ros2::navSatFixProblem(m).empty());
  const GnssFix g = ros2::fromNavSatFix(m, ros2::fromRos2Time(m.header_.stamp_), {5, 5, 10});
  CHECK(g.header.t == 7'000'000'005);
  CHECK(g.llh.x() == Approx(30.5 * kPi / 180).epsilon(1e-15));
  CHECK(g.llh.y() == Approx(-114.25 * kPi / 180).epsilon(1e-15));
  CHECK(g.llh.z() == 42.0);
  CHECK(g.pos_std_enu == Eigen::Vector3d(2, 3, 4));
  CHECK(g.valid);
  CHECK_FALSE(g.has_velocity);
  CHECK(g.vel_enu == Eigen::Vector3d::Zero());

  auto unknown = m;
  unknown.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_;
  CHECK(ros2::fromNavSatFix(unknown, 0, {5, 6, 10}).pos_std_enu == Eigen::Vector3d(5, 6, 10));

  // imanav -> ROS -> imanav: the sigmas exactly (sqrt(s * s) == s), the
  // angles within one ulp, most of them exactly.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> lat(-kPi / 2, kPi / 2), lon(-kPi, kPi), sd(0, 30);
  int exact = 0;
  constexpr int kCount = 100000;
  double worst = 0;
  for (int i = 0; i < kCount; ++i) {
    GnssFix in;
    in.header.t = static_cast<Timestamp>(rng() % 2'000'000'000'000'000'000ull);
    in.llh = {lat(rng), lon(rng), sd(rng) * 100 - 500};
    in.pos_std_enu = {sd(rng), sd(rng), sd(rng)};
    sensor_msgs_msg_dds__NavSatFix_ msg{};
    ros2::toNavSatFix(in, msg);
    REQUIRE(ros2::navSatFixProblem(msg).empty());
    REQUIRE(msg.position_covariance_type_ == sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_DIAGONAL_KNOWN_);
    const GnssFix out = ros2::fromNavSatFix(msg, ros2::fromRos2Time(msg.header_.stamp_), {1, 1, 1});
    REQUIRE(out.header.t == in.header.t);
    REQUIRE(out.pos_std_enu == in.pos_std_enu);
    REQUIRE(out.llh.z() == in.llh.z());
    for (int k = 0; k < 2; ++k) {
      const double ulp = std::nextafter(std::abs(in.llh[k]), 10.0) - std::abs(in.llh[k]);
      worst = std::max(worst, std::abs(out.llh[k] - in.llh[k]) / ulp);
    }
    exact += out.llh.head<2>() == in.llh.head<2>();
  }
  CHECK(worst <= 1.0);
  CHECK(exact > kCount * 8 / 10);
  std::printf("ros2 NavSatFix round trip: %d of %d fixes exact, the others within %.0f ulp\n", exact, kCount, worst);

  GnssFix invalid;
  invalid.valid = false;
  sensor_msgs_msg_dds__NavSatFix_ msg{};
  ros2::toNavSatFix(invalid, msg);
  CHECK_FALSE(ros2::hasFix(msg));
  CHECK(msg.status_.status_ == 255);  // int8 -1
}

TEST_CASE("an unusable ROS 2 NavSatFix is named, one without a fix is not checked", "[ros2][sensors]") {
  auto m = fixMessage();
  m.latitude_ = std::numeric_limits<double>::quiet_NaN();
  CHECK(ros2::navSatFixProblem(m) == "latitude, longitude or altitude is not finite");
  m.status_.status_ = sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_NO_FIX_;
  CHECK(ros2::navSatFixProblem(m).empty());
  CHECK_FALSE(ros2::hasFix(m));
  m = fixMessage();
  m.latitude_ = 91;
  CHECK_THAT(ros2::navSatFixProblem(m), Catch::Contains("outside [-90, 90]"));
  m = fixMessage();
  m.position_covariance_[4] = -1;
  CHECK_THAT(ros2::navSatFixProblem(m), Catch::Contains("position_covariance[4] = -1"));
  m.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_;
  CHECK(ros2::navSatFixProblem(m).empty());  // not used when unknown
  m.position_covariance_type_ = 4;
  CHECK_THAT(ros2::navSatFixProblem(m), Catch::Contains("position_covariance_type 4 is not 0..3"));
}

TEST_CASE("stamps of a ROS 2 stream must increase, the error names topic and sample", "[ros2][sensors]") {
  ros2::StampOrder order("node 'imu'", "/imu/data", 1'000'000'000);
  CHECK(order.next({1, 0}) == 0);
  CHECK(order.next({1, 10'000'000}) == 10'000'000);
  CHECK(order.index() == 1);
  CHECK_THROWS_WITH(order.next({1, 10'000'000}),
                    "node 'imu': /imu/data sample 2 (stamp 1.010000000 s): its time 0.010000000 s is not after the "
                    "previous sample's 0.010000000 s (the stream must be in timestamp order)");
  CHECK_THROWS_WITH(order.fail({2, 5}, "angular_velocity is not finite"),
                    "node 'imu': /imu/data sample 2 (stamp 2.000000005 s): angular_velocity is not finite");
}

TEST_CASE("turning ROS 2 samples into imanav's allocates nothing", "[ros2][sensors]") {
  // The sources' work per sample after DDS has handed it over: the checks,
  // the conversion, the order check (Cyclone's own receive path allocates,
  // docs/ros2.md "Allocation").
  sensor_msgs_msg_dds__Imu_ imu = imuMessage({0.1, 0.2, 0.3}, {0.0, 0.1, 9.8});
  sensor_msgs_msg_dds__NavSatFix_ fix = fixMessage();
  ros2::StampOrder imu_order("node 'imu'", "/imu/data", 0), fix_order("node 'fix'", "/gnss/fix", 0);
  const Eigen::Vector3d unknown(5, 5, 10);
  double sum = 0;
  alloc_counter::start();
  for (int k = 0; k < 1000; ++k) {
    imu.header_.stamp_ = {k / 100, static_cast<std::uint32_t>(k % 100) * 10'000'000u};
    fix.header_.stamp_ = {k, 0};
    if (!ros2::imuProblem(imu).empty() || !ros2::navSatFixProblem(fix).empty()) break;
    const ImuSample s = ros2::fromImu(imu, imu_order.next(imu.header_.stamp_), 0);
    const GnssFix g = ros2::fromNavSatFix(fix, fix_order.next(fix.header_.stamp_), unknown);
    const Message m(s), n(g);
    sum += std::get<ImuSample>(m).angular_rate.x() + std::get<GnssFix>(n).llh.x();
  }
  const long allocations = alloc_counter::stop();
  CHECK(sum > 0);
  CHECK(allocations == 0);
}
