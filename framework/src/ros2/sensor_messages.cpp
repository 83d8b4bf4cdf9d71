#include "imanav/ros2/sensor_messages.hpp"

#include <cmath>
#include <string_view>

#include "imanav/ros2/nav_messages.hpp"

namespace imanav::ros2 {

namespace {

constexpr Timestamp kSecond = 1'000'000'000;

// v_rfu from v_flu: (x, y, z)_rfu = (-y, x, z)_flu (fluToRfu(), written out
// so that it is exact).
Eigen::Vector3d rfuOf(const geometry_msgs_msg_dds__Vector3_& flu) { return {-flu.y_, flu.x_, flu.z_}; }
geometry_msgs_msg_dds__Vector3_ fluOf(const Eigen::Vector3d& rfu) { return {rfu.y(), -rfu.x(), rfu.z()}; }

bool finite(const geometry_msgs_msg_dds__Vector3_& v) {
  return std::isfinite(v.x_) && std::isfinite(v.y_) && std::isfinite(v.z_);
}

std::string stampProblem(const builtin_interfaces_msg_dds__Time_& stamp) {
  if (stamp.nanosec_ >= kSecond) {
    return "header.stamp.nanosec " + std::to_string(stamp.nanosec_) + " is not below 1e9";
  }
  return {};
}

}  // namespace

Timestamp fromRos2Time(const builtin_interfaces_msg_dds__Time_& stamp) {
  return static_cast<Timestamp>(stamp.sec_) * kSecond + static_cast<Timestamp>(stamp.nanosec_);
}

std::string imuProblem(const sensor_msgs_msg_dds__Imu_& msg) {
  if (auto p = stampProblem(msg.header_.stamp_); !p.empty()) return p;
  if (!finite(msg.angular_velocity_)) return "angular_velocity is not finite";
  if (!finite(msg.linear_acceleration_)) return "linear_acceleration is not finite";
  if (msg.angular_velocity_covariance_[0] == -1.0) {
    return "angular_velocity_covariance[0] is -1: the publisher provides no angular velocity";
  }
  if (msg.linear_acceleration_covariance_[0] == -1.0) {
    return "linear_acceleration_covariance[0] is -1: the publisher provides no linear acceleration";
  }
  return {};
}

ImuSample fromImu(const sensor_msgs_msg_dds__Imu_& msg, Timestamp t, std::uint32_t imu_index) {
  ImuSample s;
  s.header.t = t;
  s.imu_index = imu_index;
  s.angular_rate = rfuOf(msg.angular_velocity_);
  s.specific_force = rfuOf(msg.linear_acceleration_);
  return s;
}

void toImu(const ImuSample& s, sensor_msgs_msg_dds__Imu_& out) {
  out.header_.stamp_ = ros2Time(s.header.t);
  out.orientation_ = {0.0, 0.0, 0.0, 1.0};
  for (int i = 0; i < 9; ++i) {
    out.orientation_covariance_[i] = 0.0;
    out.angular_velocity_covariance_[i] = 0.0;
    out.linear_acceleration_covariance_[i] = 0.0;
  }
  out.orientation_covariance_[0] = -1.0;  // not provided
  out.angular_velocity_ = fluOf(s.angular_rate);
  out.linear_acceleration_ = fluOf(s.specific_force);
}

bool hasFix(const sensor_msgs_msg_dds__NavSatFix_& msg) {
  return msg.status_.status_ != sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_NO_FIX_;
}

std::string navSatFixProblem(const sensor_msgs_msg_dds__NavSatFix_& msg) {
  if (auto p = stampProblem(msg.header_.stamp_); !p.empty()) return p;
  if (!hasFix(msg)) return {};
  if (!std::isfinite(msg.latitude_) || !std::isfinite(msg.longitude_) || !std::isfinite(msg.altitude_)) {
    return "latitude, longitude or altitude is not finite";
  }
  if (std::abs(msg.latitude_) > 90.0) return "latitude " + std::to_string(msg.latitude_) + " deg is outside [-90, 90]";
  if (msg.position_covariance_type_ > sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_KNOWN_) {
    return "position_covariance_type " + std::to_string(msg.position_covariance_type_) + " is not 0..3";
  }
  if (msg.position_covariance_type_ != sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_) {
    for (int i = 0; i < 3; ++i) {
      const double v = msg.position_covariance_[4 * i];
      if (!std::isfinite(v) || v < 0) {
        return "position_covariance[" + std::to_string(4 * i) + "] = " + std::to_string(v) +
               " is not a variance (finite, >= 0)";
      }
    }
  }
  return {};
}

GnssFix fromNavSatFix(const sensor_msgs_msg_dds__NavSatFix_& msg, Timestamp t, const Eigen::Vector3d& unknown_sigma_enu) {
  GnssFix g;
  g.header.t = t;
  g.llh = {msg.latitude_ / kDegreesPerRadian, msg.longitude_ / kDegreesPerRadian, msg.altitude_};
  if (msg.position_covariance_type_ == sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_) {
    g.pos_std_enu = unknown_sigma_enu;
  } else {
    g.pos_std_enu = {std::sqrt(msg.position_covariance_[0]), std::sqrt(msg.position_covariance_[4]),
                     std::sqrt(msg.position_covariance_[8])};
  }
  g.vel_enu.setZero();
  g.vel_std_enu.setZero();
  g.valid = hasFix(msg);
  g.has_velocity = false;
  return g;
}

void toNavSatFix(const GnssFix& g, sensor_msgs_msg_dds__NavSatFix_& out) {
  out.header_.stamp_ = ros2Time(g.header.t);
  out.status_.status_ = g.valid ? sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_FIX_
                                : sensor_msgs_msg_dds__NavSatStatus_Constants_STATUS_NO_FIX_;
  out.status_.service_ = sensor_msgs_msg_dds__NavSatStatus_Constants_SERVICE_GPS_;
  out.latitude_ = g.llh.x() * kDegreesPerRadian;
  out.longitude_ = g.llh.y() * kDegreesPerRadian;
  out.altitude_ = g.llh.z();
  for (int i = 0; i < 9; ++i) out.position_covariance_[i] = 0.0;
  for (int i = 0; i < 3; ++i) out.position_covariance_[4 * i] = g.pos_std_enu[i] * g.pos_std_enu[i];
  out.position_covariance_type_ = sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_DIAGONAL_KNOWN_;
}

}  // namespace imanav::ros2
