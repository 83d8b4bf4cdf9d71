#pragma once
// Sensor-level fusion of a calibrated IMU array into one "virtual IMU":
// weighted least squares of the rotated samples,
//   w = sum_j Wg_j R_j^T w_j / sum_j Wg_j,
//   f = sum_j Wa_j (R_j^T f_j - dw x r_j - w x (w x r_j)) / sum_j Wa_j,
// R_j = R_(ref)^(j) rotating reference vectors into IMU j axes (eq. 1),
// r_j the lever arm of IMU j in the reference frame (default zero, as in the
// paper), dw the angular acceleration (backward difference of w).
// With identical IMUs the weights are equal and the noise variance is 1/N.
#include <span>
#include <vector>

#include "imanav/nav/types.hpp"

namespace imanav::fusion {

struct VirtualImuConfig {
  int imu_count = 5;
  std::vector<Eigen::Matrix3d> rotation_from_reference;  // R_j; empty: identity (calibrated data)
  std::vector<Eigen::Vector3d> lever_arm;                // r_j [m]; empty: zero
  std::vector<double> gyro_weight;                       // inverse variances; empty: equal
  std::vector<double> accel_weight;
};

class VirtualImu {
 public:
  // Throws std::invalid_argument for inconsistent sizes or weights.
  explicit VirtualImu(VirtualImuConfig config);

  // Fuses one epoch; included[i] selects the IMUs (nullptr: all).
  nav::ImuMeasurement fuse(std::span<const nav::ImuMeasurement> samples, const bool* included = nullptr);

 private:
  VirtualImuConfig config_;
  bool has_lever_ = false;
  Eigen::Vector3d prev_rate_ = Eigen::Vector3d::Zero();
  Timestamp prev_t_ = 0;
  bool has_prev_ = false;
};

}  // namespace imanav::fusion
