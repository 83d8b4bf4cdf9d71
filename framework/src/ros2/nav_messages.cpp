#include "imanav/ros2/nav_messages.hpp"

#include <cmath>

#include "imanav/nav/earth.hpp"
#include "imanav/nav/geodetic.hpp"

namespace imanav::ros2 {

namespace {

// d[E N U] / d[L lambda h] at llh (llhDeltaToEnu is linear in the difference).
Eigen::Matrix3d llhToEnuJacobian(const Eigen::Vector3d& llh) {
  Eigen::Matrix3d j;
  for (int i = 0; i < 3; ++i) j.col(i) = nav::llhDeltaToEnu(llh, Eigen::Vector3d::Unit(i));
  return j;
}

template <int N>
void store(const Eigen::Matrix<double, N, N>& m, double* out) {
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c < N; ++c) out[r * N + c] = m(r, c);  // row major
  }
}

}  // namespace

Eigen::Matrix3d fluToRfu() {
  Eigen::Matrix3d r;
  r << 0, -1, 0,  //
      1, 0, 0,    //
      0, 0, 1;
  return r;
}

builtin_interfaces_msg_dds__Time_ ros2Time(Timestamp t) {
  constexpr Timestamp kSecond = 1'000'000'000;
  Timestamp sec = t / kSecond;
  Timestamp ns = t % kSecond;
  if (ns < 0) {
    ns += kSecond;
    --sec;
  }
  return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(ns)};
}

void toOdometry(const NavSolution& n, const nav::LocalFrame& map, nav_msgs_msg_dds__Odometry_& out) {
  out.header_.stamp_ = ros2Time(n.header.t);
  const bool has_attitude = (n.flags & kNavHasAttitude) != 0;
  const Eigen::Matrix3d c_nb = n.q_nb.toRotationMatrix();  // RFU body -> ENU
  const Eigen::Vector3d p = map.toEnu(n.llh);
  out.pose_.pose_.position_ = {p.x(), p.y(), p.z()};
  const Eigen::Quaterniond q = has_attitude ? Eigen::Quaterniond(c_nb * fluToRfu()).normalized()
                                            : Eigen::Quaterniond::Identity();
  out.pose_.pose_.orientation_ = {q.x(), q.y(), q.z(), q.w()};
  const Eigen::Matrix3d c_flu_n = fluToRfu().transpose() * c_nb.transpose();  // ENU -> FLU body
  const Eigen::Vector3d v = c_flu_n * n.vel_enu;
  out.twist_.twist_.linear_ = {v.x(), v.y(), v.z()};
  out.twist_.twist_.angular_ = {0.0, 0.0, 0.0};

  Eigen::Matrix<double, 6, 6> pose = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> twist = Eigen::Matrix<double, 6, 6>::Zero();
  if (n.flags & kNavHasCovariance) {
    // [phi, dV, dllh] -> [phi, dV, dENU], then the pose takes (position, attitude).
    const Eigen::Matrix3d j = llhToEnuJacobian(n.llh);
    const Eigen::Matrix3d p_pp = j * n.covariance.block<3, 3>(6, 6) * j.transpose();
    const Eigen::Matrix3d p_pa = j * n.covariance.block<3, 3>(6, 0);
    pose.block<3, 3>(0, 0) = p_pp;
    pose.block<3, 3>(0, 3) = p_pa;
    pose.block<3, 3>(3, 0) = p_pa.transpose();
    pose.block<3, 3>(3, 3) = n.covariance.block<3, 3>(0, 0);
    twist.block<3, 3>(0, 0) = c_flu_n * n.covariance.block<3, 3>(3, 3) * c_flu_n.transpose();
  }
  if (!has_attitude) {
    pose.block<3, 3>(0, 3).setZero();
    pose.block<3, 3>(3, 0).setZero();
    pose.block<3, 3>(3, 3) = kUnknownVariance * Eigen::Matrix3d::Identity();
  }
  twist.block<3, 3>(3, 3) = kUnknownVariance * Eigen::Matrix3d::Identity();
  store<6>(pose, out.pose_.covariance_);
  store<6>(twist, out.twist_.covariance_);
}

void toNavSatFix(const NavSolution& n, sensor_msgs_msg_dds__NavSatFix_& out) {
  out.header_.stamp_ = ros2Time(n.header.t);
  out.status_.status_ = sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_FIX_;
  out.status_.service_ = sensor_msgs_msg_dds__NavSatStatus_Constants_SERVICE_GPS_;
  out.latitude_ = n.llh.x() * kDegreesPerRadian;
  out.longitude_ = n.llh.y() * kDegreesPerRadian;
  out.altitude_ = n.llh.z();
  if (n.flags & kNavHasCovariance) {
    store<3>(nav::llhCovarianceToEnu(n.llh, n.covariance.block<3, 3>(6, 6)), out.position_covariance_);
    out.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_KNOWN_;
  } else {
    store<3>(Eigen::Matrix3d::Zero().eval(), out.position_covariance_);
    out.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_;
  }
}

}  // namespace imanav::ros2
