#pragma once
// imanav's navigation solution as ROS 2 messages (docs/ros2.md), the frames
// converted once here: ROS's body frame is x forward, y left, z up (FLU,
// REP-103), imanav's x right, y forward, z up (RFU, docs/frames.md); both
// use ENU for the world. Strings (frame ids) are the caller's.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/nav/local_frame.hpp"
#include "imanav/runtime/messages.hpp"
#include "nav_msgs/msg/Odometry_.h"
#include "sensor_msgs/msg/NavSatFix_.h"

namespace imanav::ros2 {

// The rotation from ROS's FLU body frame to imanav's RFU one: v_rfu = R v_flu.
Eigen::Matrix3d fluToRfu();

// Variance written for what a solution does not know (the angular twist; the
// attitude of a solution without one): "not measured" to a ROS consumer.
inline constexpr double kUnknownVariance = 1e9;

// Degrees per radian: NavSatFix's degrees are rad * kDegreesPerRadian, and
// back deg / kDegreesPerRadian (sensor_messages.hpp).
inline constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

// A data timestamp (ns) as builtin_interfaces/Time: sec = floor(t / 1 s),
// nanosec in [0, 1e9).
builtin_interfaces_msg_dds__Time_ ros2Time(Timestamp t);

// nav_msgs/Odometry of `n` (header.stamp from the data; frame ids left as
// they are): the pose in the ENU plane of `map` (position in metres from
// its origin, orientation of the FLU body), the twist in the FLU body
// frame. Covariances from n.covariance when it has one (kNavHasCovariance,
// else zeros): the pose's over (E, N, U, rotation about E, N, U), the
// position in metres of the ENU plane at the solution; the twist's linear
// block the velocity covariance rotated into the body (the attitude's share
// left out), its angular block kUnknownVariance (not estimated).
void toOdometry(const NavSolution& n, const nav::LocalFrame& map, nav_msgs_msg_dds__Odometry_& out);

// sensor_msgs/NavSatFix of `n`: latitude and longitude in degrees, the
// ellipsoidal height, the ENU position covariance (COVARIANCE_TYPE_KNOWN,
// UNKNOWN without one), status STATUS_FIX, service GPS.
void toNavSatFix(const NavSolution& n, sensor_msgs_msg_dds__NavSatFix_& out);

}  // namespace imanav::ros2
