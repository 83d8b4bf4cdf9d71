#pragma once
// ROS 2 sensor messages as imanav's (docs/ros2.md, "The sources"), the
// inverse of nav_messages.hpp: sensor_msgs/Imu <-> ImuSample and
// sensor_msgs/NavSatFix <-> GnssFix, units and frames converted once here.
//
//   body vectors   ROS FLU (REP-103) <-> imanav RFU (docs/frames.md):
//                  v_rfu = fluToRfu() v_flu, i.e. (x, y, z)_rfu = (-y, x, z)_flu;
//                  a swap and a sign, exact in floating point both ways.
//   IMU values     ROS gives rates (rad/s, m/s^2); ImuSample carries rates
//                  too (the means over (t - dt, t]), so the values pass
//                  without the sample interval, and the first sample is a
//                  sample like any other (a strapdown primes on it).
//   latitude/lon.  degrees <-> radians: rad = deg / (180/pi), the inverse
//                  of toNavSatFix's deg = rad * (180/pi) (recovers the
//                  radians exactly for most values, 83 % of random
//                  latitudes and longitudes, the others within 1 ulp).
//   altitude       metres above the WGS-84 ellipsoid, as imanav's h.
//   covariance     NavSatFix's ENU position covariance (m^2, row major):
//                  GnssFix keeps the 1-sigma of its diagonal,
//                  sqrt(sigma^2) == sigma exactly; the off-diagonal terms
//                  of COVARIANCE_TYPE_KNOWN are not carried.
//   time           header.stamp (data time) minus a time origin, in ns.
#include <string>

#include <Eigen/Core>

#include "imanav/runtime/messages.hpp"
#include "sensor_msgs/msg/Imu_.h"
#include "sensor_msgs/msg/NavSatFix_.h"

namespace imanav::ros2 {

// builtin_interfaces/Time as a Timestamp (ns): sec * 1e9 + nanosec. The
// inverse of ros2Time (nav_messages.hpp).
Timestamp fromRos2Time(const builtin_interfaces_msg_dds__Time_& stamp);

// What makes a sample unusable, or "" when it is fine: a nanosec of 1e9 or
// more, a non-finite rate or specific force, angular_velocity_covariance[0]
// or linear_acceleration_covariance[0] of -1 (ROS: "not provided").
std::string imuProblem(const sensor_msgs_msg_dds__Imu_& msg);

// The sample's rates in imanav's RFU sensor frame, stamped t (the caller's
// data time of header.stamp). Check imuProblem first.
ImuSample fromImu(const sensor_msgs_msg_dds__Imu_& msg, Timestamp t, std::uint32_t imu_index);

// sensor_msgs/Imu of `s` (frame_id left as it is): FLU rates, stamp t,
// orientation not provided (orientation_covariance[0] = -1), the rate
// covariances zero ("unknown").
void toImu(const ImuSample& s, sensor_msgs_msg_dds__Imu_& out);

// NavSatStatus STATUS_NO_FIX (-1): the receiver has no position.
bool hasFix(const sensor_msgs_msg_dds__NavSatFix_& msg);

// What makes a fix unusable, or "": a nanosec of 1e9 or more, a non-finite
// latitude, longitude or altitude, a latitude outside [-90, 90] deg, a
// covariance type above KNOWN, a negative or non-finite variance on the
// diagonal (when the type is not UNKNOWN). A fix without one (hasFix false)
// is not checked.
std::string navSatFixProblem(const sensor_msgs_msg_dds__NavSatFix_& msg);

// The fix as a GnssFix stamped t: llh in rad, rad, m; pos_std_enu the
// square roots of the covariance's diagonal, or `unknown_sigma_enu` for
// COVARIANCE_TYPE_UNKNOWN; no velocity (has_velocity false, zeros).
GnssFix fromNavSatFix(const sensor_msgs_msg_dds__NavSatFix_& msg, Timestamp t, const Eigen::Vector3d& unknown_sigma_enu);

// sensor_msgs/NavSatFix of `g` (frame_id left as it is): degrees, the
// diagonal covariance pos_std_enu^2 (COVARIANCE_TYPE_DIAGONAL_KNOWN),
// status STATUS_FIX (STATUS_NO_FIX when !g.valid), service GPS.
void toNavSatFix(const GnssFix& g, sensor_msgs_msg_dds__NavSatFix_& out);

}  // namespace imanav::ros2
