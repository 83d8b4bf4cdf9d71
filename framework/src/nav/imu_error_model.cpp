#include "imanav/nav/imu_error_model.hpp"

#include <Eigen/LU>

#include "imanav/nav/attitude.hpp"

namespace imanav::nav {

Eigen::Matrix3d nonOrthogonalityMatrix(const Eigen::Vector3d& d) {
  Eigen::Matrix3d m;
  m << 0.0, d.z(), -d.y(),  //
      -d.z(), 0.0, d.x(),   //
      d.y(), -d.x(), 0.0;
  return m;
}

Eigen::Matrix3d triadMatrix(const SensorTriadErrors& e, const Eigen::Matrix3d& rotation_from_reference) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  return e.scale.asDiagonal() * (I + nonOrthogonalityMatrix(e.nonorthogonality)) * (I - skew(e.misalignment)) *
         rotation_from_reference;
}

ImuErrorApplier::ImuErrorApplier(const ImuDeterministicErrors& e)
    : accel_matrix_(triadMatrix(e.accel, e.rotation_from_reference)),
      gyro_matrix_(triadMatrix(e.gyro, e.rotation_from_reference)),
      accel_bias_(e.accel.bias),
      gyro_bias_(e.gyro.bias) {}

ImuMeasurement ImuErrorApplier::apply(const ImuMeasurement& truth) const {
  ImuMeasurement raw = truth;
  raw.accel = accel_matrix_ * truth.accel + accel_bias_;
  raw.gyro = gyro_matrix_ * truth.gyro + gyro_bias_;
  return raw;
}

ImuMeasurement applyDeterministicErrors(const ImuMeasurement& truth, const ImuDeterministicErrors& e) {
  return ImuErrorApplier(e).apply(truth);
}

ImuCalibrator::ImuCalibrator(const ImuDeterministicErrors& c)
    : accel_inverse_(triadMatrix(c.accel, c.rotation_from_reference).inverse()),
      gyro_inverse_(triadMatrix(c.gyro, c.rotation_from_reference).inverse()),
      accel_bias_(c.accel.bias),
      gyro_bias_(c.gyro.bias) {}

ImuMeasurement ImuCalibrator::apply(const ImuMeasurement& raw) const {
  ImuMeasurement out = raw;
  out.accel = accel_inverse_ * (raw.accel - accel_bias_);
  out.gyro = gyro_inverse_ * (raw.gyro - gyro_bias_);
  return out;
}

SensorErrorResidual residualAfterCalibration(const ImuDeterministicErrors& truth,
                                             const ImuDeterministicErrors& calibration) {
  const Eigen::Matrix3d ma_c = triadMatrix(calibration.accel, calibration.rotation_from_reference).inverse();
  const Eigen::Matrix3d mg_c = triadMatrix(calibration.gyro, calibration.rotation_from_reference).inverse();
  SensorErrorResidual r;
  r.accel_matrix = ma_c * triadMatrix(truth.accel, truth.rotation_from_reference) - Eigen::Matrix3d::Identity();
  r.gyro_matrix = mg_c * triadMatrix(truth.gyro, truth.rotation_from_reference) - Eigen::Matrix3d::Identity();
  r.accel_bias = ma_c * (truth.accel.bias - calibration.accel.bias);
  r.gyro_bias = mg_c * (truth.gyro.bias - calibration.gyro.bias);
  return r;
}

}  // namespace imanav::nav
