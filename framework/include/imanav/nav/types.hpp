#pragma once
// Plain navigation data types shared by the navigation maths, the simulators
// and the data readers. All quantities SI: rad, rad/s, m, m/s, m/s^2.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/time.hpp"

namespace imanav::nav {

// One IMU sample: mean angular rate and specific force over the interval
// (t - dt, t], expressed in that IMU's own sensor frame.
struct ImuMeasurement {
  Timestamp t = 0;
  int imu_index = 0;
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   // rad/s
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  // m/s^2 (specific force)
};

// Navigation state in the local-level ENU frame n.
struct NavState {
  Timestamp t = 0;
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  // C_b^n as a unit quaternion
  Eigen::Vector3d vel_enu = Eigen::Vector3d::Zero();        // m/s, East-North-Up
  Eigen::Vector3d llh = Eigen::Vector3d::Zero();            // latitude rad, longitude rad, height m
};

// A GNSS position/velocity fix.
struct GnssMeasurement {
  Timestamp t = 0;
  Eigen::Vector3d llh = Eigen::Vector3d::Zero();          // rad, rad, m
  Eigen::Vector3d vel_enu = Eigen::Vector3d::Zero();      // m/s
  Eigen::Vector3d pos_std_enu = Eigen::Vector3d::Zero();  // m (1 sigma, E N U)
  Eigen::Vector3d vel_std_enu = Eigen::Vector3d::Zero();  // m/s (1 sigma, E N U)
  bool valid = true;
  bool has_velocity = true;
};

// Ground truth at one IMU epoch: the navigation state plus the error-free
// body-frame specific force and angular rate (both w.r.t. the inertial frame).
// f_b and w_ib_b are the means over (t - dt, t], exactly what an error-free
// ImuMeasurement at t carries; the *_instant fields are the values at t.
struct TruthSample {
  NavState nav;
  Eigen::Vector3d f_b = Eigen::Vector3d::Zero();     // m/s^2
  Eigen::Vector3d w_ib_b = Eigen::Vector3d::Zero();  // rad/s
  Eigen::Vector3d f_b_instant = Eigen::Vector3d::Zero();     // m/s^2
  Eigen::Vector3d w_ib_b_instant = Eigen::Vector3d::Zero();  // rad/s
};

}  // namespace imanav::nav
