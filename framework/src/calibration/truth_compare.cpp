#include "imanav/calibration/truth_compare.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "imanav/nav/imu_error_model.hpp"

namespace imanav::calibration {

Eigen::Vector3d triadRotation(const nav::SensorTriadErrors& e) {
  const Eigen::Matrix3d x = e.scale.cwiseInverse().asDiagonal() * nav::triadMatrix(e, Eigen::Matrix3d::Identity());
  const Eigen::Matrix3d s = 0.5 * (x - x.transpose());
  return -Eigen::Vector3d(s(2, 1), s(0, 2), s(1, 0));
}

GroupErrors compareCalibrations(const nav::ImuArrayCalibration& est, const nav::ImuArrayCalibration& truth) {
  if (est.imus.size() != truth.imus.size() || est.reference_imu != truth.reference_imu) {
    throw std::invalid_argument("estimate and truth differ in IMU count or reference IMU");
  }
  GroupErrors e{{"accel_scale", 0.0}, {"accel_nonorth", 0.0}, {"accel_bias", 0.0}, {"gyro_scale", 0.0},
                {"gyro_nonorth", 0.0}, {"gyro_bias", 0.0}, {"misalignment", 0.0}};
  auto worst = [&e](const char* group, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    e[group] = std::max(e[group], (a - b).cwiseAbs().maxCoeff());
  };
  for (std::size_t j = 0; j < est.imus.size(); ++j) {
    const auto& a = est.imus[j];
    const auto& t = truth.imus[j];
    worst("accel_scale", a.accel.scale, t.accel.scale);
    worst("accel_bias", a.accel.bias, t.accel.bias);
    worst("gyro_scale", a.gyro.scale, t.gyro.scale);
    worst("gyro_bias", a.gyro.bias, t.gyro.bias);
    const bool ref = static_cast<int>(j) == est.reference_imu;
    worst(ref ? "accel_nonorth" : "misalignment", triadRotation(a.accel), triadRotation(t.accel));
    worst(ref ? "gyro_nonorth" : "misalignment", triadRotation(a.gyro), triadRotation(t.gyro));
  }
  return e;
}

std::string groupErrorsJson(const GroupErrors& errors) {
  std::ostringstream o;
  o << std::setprecision(6) << "{";
  bool first = true;
  for (const auto& [k, v] : errors) {
    o << (first ? "" : ", ") << "\"" << k << "\": " << v;
    first = false;
  }
  o << "}";
  return o.str();
}

}  // namespace imanav::calibration
