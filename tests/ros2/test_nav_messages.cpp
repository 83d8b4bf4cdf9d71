// imanav's navigation solution as ROS 2 Odometry and NavSatFix: ROS's FLU
// body (REP-103) from imanav's RFU one, ENU kept, stamps from the data,
// covariances moved into ROS's orders and units.
#include <catch2/catch.hpp>

#include <cmath>

#include "imanav/nav/earth.hpp"
#include "imanav/ros2/diagnostics.hpp"
#include "imanav/ros2/nav_messages.hpp"

using namespace imanav;

namespace {

constexpr double kPi = 3.14159265358979323846;

NavSolution solution(double yaw_about_up) {
  NavSolution n;
  n.header.t = 12'345'678'901;
  n.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_about_up, Eigen::Vector3d::UnitZ()));
  n.llh = {0.6, 2.1, 120.0};
  n.vel_enu = {2.0, 10.0, -0.5};
  n.flags = kNavHasAttitude;
  return n;
}

Eigen::Quaterniond orientationOf(const nav_msgs_msg_dds__Odometry_& m) {
  const auto& q = m.pose_.pose_.orientation_;
  return {q.w_, q.x_, q.y_, q.z_};
}

}  // namespace

TEST_CASE("ROS 2 stamps are the data's time in sec + nanosec", "[ros2][nav]") {
  auto t = ros2::ros2Time(12'345'678'901);
  CHECK(t.sec_ == 12);
  CHECK(t.nanosec_ == 345'678'901u);
  t = ros2::ros2Time(0);
  CHECK((t.sec_ == 0 && t.nanosec_ == 0));
  t = ros2::ros2Time(-1);  // before the epoch: floor, nanosec stays positive
  CHECK(t.sec_ == -1);
  CHECK(t.nanosec_ == 999'999'999u);
}

TEST_CASE("a vehicle heading north is yaw +90 deg in ROS, its velocity forward-left-up", "[ros2][nav]") {
  // imanav's body y (forward) along ENU y (north): C_b^n = I.
  const NavSolution n = solution(0.0);
  const nav::LocalFrame map(n.llh);
  nav_msgs_msg_dds__Odometry_ m{};
  ros2::toOdometry(n, map, m);
  // ROS's x (forward) points north: a rotation of +90 deg about Up.
  const Eigen::Quaterniond expected(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  CHECK(orientationOf(m).angularDistance(expected) < 1e-12);
  // 10 m/s north = forward, 2 m/s east = to the right (-y in FLU), -0.5 up.
  CHECK(m.twist_.twist_.linear_.x_ == Approx(10.0).margin(1e-12));
  CHECK(m.twist_.twist_.linear_.y_ == Approx(-2.0).margin(1e-12));
  CHECK(m.twist_.twist_.linear_.z_ == Approx(-0.5).margin(1e-12));
  CHECK(m.header_.stamp_.sec_ == 12);
  // At the map origin.
  CHECK(std::abs(m.pose_.pose_.position_.x_) < 1e-9);
  CHECK(std::abs(m.pose_.pose_.position_.y_) < 1e-9);
  CHECK(std::abs(m.pose_.pose_.position_.z_) < 1e-9);
}

TEST_CASE("a vehicle heading east is ROS's identity orientation and is placed in ENU from the map origin",
          "[ros2][nav]") {
  // Body y (forward) to ENU x (east): -90 deg about Up.
  NavSolution n = solution(-kPi / 2);
  const nav::LocalFrame map(n.llh);
  n.llh.x() += 1e-5;  // about 64 m north
  nav_msgs_msg_dds__Odometry_ m{};
  ros2::toOdometry(n, map, m);
  CHECK(orientationOf(m).angularDistance(Eigen::Quaterniond::Identity()) < 1e-12);
  CHECK(m.twist_.twist_.linear_.x_ == Approx(2.0).margin(1e-12));   // east = forward
  CHECK(m.twist_.twist_.linear_.y_ == Approx(10.0).margin(1e-12));  // north = left
  const Eigen::Vector3d enu = map.toEnu(n.llh);
  CHECK(m.pose_.pose_.position_.x_ == enu.x());
  CHECK(m.pose_.pose_.position_.y_ == enu.y());
  CHECK(m.pose_.pose_.position_.y_ == Approx(1e-5 * (nav::meridianRadius(0.6) + 120.0)).epsilon(1e-6));
}

TEST_CASE("covariances in ROS's order and units", "[ros2][nav]") {
  NavSolution n = solution(0.0);  // heading north: FLU x = north, y = west
  n.flags |= kNavHasCovariance;
  n.covariance.setZero();
  for (int i = 0; i < 9; ++i) n.covariance(i, i) = 1.0 + i;  // phi 1..3, dV 4..6, dllh 7..9 (placeholders)
  n.covariance(6, 6) = 4e-14;  // dL [rad^2]
  n.covariance(7, 7) = 9e-14;  // dlambda
  n.covariance(6, 0) = n.covariance(0, 6) = 1e-8;  // dL with phi_E
  const nav::LocalFrame map(n.llh);
  nav_msgs_msg_dds__Odometry_ m{};
  ros2::toOdometry(n, map, m);
  const double rm = nav::meridianRadius(0.6) + 120.0, rn = nav::normalRadius(0.6) + 120.0;
  const double* pose = m.pose_.covariance_;  // 6x6 row major: E N U, rot E N U
  CHECK(pose[0] == Approx(9e-14 * std::pow(rn * std::cos(0.6), 2)).epsilon(1e-12));  // E from dlambda
  CHECK(pose[7] == Approx(4e-14 * rm * rm).epsilon(1e-12));                           // N from dL
  CHECK(pose[14] == Approx(9.0));                                                      // U = dh
  CHECK(pose[21] == 1.0);  // rotation about E = phi_E
  CHECK(pose[28] == 2.0);
  CHECK(pose[35] == 3.0);
  CHECK(pose[1 * 6 + 3] == Approx(1e-8 * rm).epsilon(1e-12));  // N with rotation about E
  CHECK(pose[3 * 6 + 1] == pose[1 * 6 + 3]);
  const double* twist = m.twist_.covariance_;
  CHECK(twist[0] == Approx(5.0));  // forward = north: dV_N
  CHECK(twist[7] == Approx(4.0));  // left = west: dV_E
  CHECK(twist[14] == Approx(6.0));
  CHECK(twist[21] == ros2::kUnknownVariance);  // the angular twist is not estimated

  sensor_msgs_msg_dds__NavSatFix_ fix{};
  ros2::toNavSatFix(n, fix);
  CHECK(fix.latitude_ == Approx(0.6 * 180 / kPi).epsilon(1e-15));
  CHECK(fix.longitude_ == Approx(2.1 * 180 / kPi).epsilon(1e-15));
  CHECK(fix.altitude_ == 120.0);
  CHECK(fix.position_covariance_type_ == sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_KNOWN_);
  CHECK(fix.position_covariance_[0] == Approx(pose[0]).epsilon(1e-12));
  CHECK(fix.position_covariance_[4] == Approx(pose[7]).epsilon(1e-12));
  CHECK(fix.status_.status_ == sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_FIX_);

  n.flags &= ~kNavHasCovariance;
  ros2::toNavSatFix(n, fix);
  CHECK(fix.position_covariance_type_ == sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_);
  CHECK(fix.position_covariance_[0] == 0.0);
  ros2::toOdometry(n, map, m);
  CHECK(m.pose_.covariance_[0] == 0.0);
  CHECK(m.pose_.covariance_[21] == 0.0);
}

TEST_CASE("a solution without attitude has an unknown orientation", "[ros2][nav]") {
  NavSolution n = solution(1.0);
  n.flags = 0;
  const nav::LocalFrame map(n.llh);
  nav_msgs_msg_dds__Odometry_ m{};
  ros2::toOdometry(n, map, m);
  CHECK(orientationOf(m).angularDistance(Eigen::Quaterniond::Identity()) == 0.0);
  CHECK(m.pose_.covariance_[21] == ros2::kUnknownVariance);
  CHECK(m.pose_.covariance_[35] == ros2::kUnknownVariance);
}

TEST_CASE("a fusion decision as a diagnostic_msgs status", "[ros2][diagnostics]") {
  ros2::DiagnosticsMessage diag;
  HealthStatus h;
  h.header.t = 7'250'000'000;
  h.node = ProducerName("compensation");
  h.level = HealthLevel::Degraded;
  h.imus_used = 4;
  h.imus_configured = 5;
  h.text = decltype(h.text)("IMU 3 excluded: innovation above the gate");
  const auto& m = diag.set(h);
  CHECK(m.header_.stamp_.sec_ == 7);
  CHECK(m.header_.stamp_.nanosec_ == 250'000'000u);
  REQUIRE(m.status_._length == 1);
  const auto& s = m.status_._buffer[0];
  CHECK(s.level_ == diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_WARN_);
  CHECK(std::string(s.name_) == "imanav/compensation");
  CHECK(std::string(s.message_) == "IMU 3 excluded: innovation above the gate");
  REQUIRE(s.values_._length == 2);
  CHECK(std::string(s.values_._buffer[0].key_) == "imus_used");
  CHECK(std::string(s.values_._buffer[0].value_) == "4");
  CHECK(std::string(s.values_._buffer[1].value_) == "5");

  h.level = HealthLevel::Fault;
  h.node = ProducerName("joint");
  h.imus_used = 1234567890;
  const auto& again = diag.set(h);
  CHECK(again.status_._buffer[0].level_ == diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_ERROR_);
  CHECK(std::string(again.status_._buffer[0].name_) == "imanav/joint");
  CHECK(std::string(again.status_._buffer[0].values_._buffer[0].value_) == "1234567890");
  h.level = HealthLevel::Ok;
  CHECK(diag.set(h).status_._buffer[0].level_ == diagnostic_msgs_msg_dds__DiagnosticStatus_Constants_OK_);
}
