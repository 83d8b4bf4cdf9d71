#include "imanav/fusion/sensor_states.hpp"

namespace imanav::fusion {

const char* toString(SensorStates s) {
  switch (s) {
    case SensorStates::kNone: return "navigation";
    case SensorStates::kBiases: return "biases";
    case SensorStates::kBiasesAndScales: return "biases_scales";
  }
  return "?";
}

int sensorStateCount(SensorStates s) {
  switch (s) {
    case SensorStates::kNone: return 0;
    case SensorStates::kBiases: return 6;
    case SensorStates::kBiasesAndScales: return 12;
  }
  return 0;
}

nav::ImuMeasurement SensorCorrection::apply(const nav::ImuMeasurement& raw) const {
  nav::ImuMeasurement m = raw;
  m.gyro = (raw.gyro - gyro_bias).cwiseQuotient(Eigen::Vector3d::Ones() + gyro_scale);
  m.accel = (raw.accel - accel_bias).cwiseQuotient(Eigen::Vector3d::Ones() + accel_scale);
  return m;
}

void SensorCorrection::absorb(const SensorCorrection& residual) {
  gyro_bias += residual.gyro_bias;
  accel_bias += residual.accel_bias;
  gyro_scale += residual.gyro_scale;
  accel_scale += residual.accel_scale;
}

void setSensorVariances(const SensorStateConfig& c, filters::StateVector& d) {
  auto square = [](double v) { return v * v; };
  if (d.size() > 9) {
    d.segment<3>(9).setConstant(square(c.initial_gyro_bias_sigma));
    d.segment<3>(12).setConstant(square(c.initial_accel_bias_sigma));
  }
  if (d.size() > 15) {
    d.segment<3>(15).setConstant(square(c.initial_gyro_scale_sigma));
    d.segment<3>(18).setConstant(square(c.initial_accel_scale_sigma));
  }
}

void setSensorNoise(const ProcessNoise& q, filters::StateVector& qc) {
  if (qc.size() > 9) {
    qc.segment<3>(9).setConstant(q.gyro_bias_psd);
    qc.segment<3>(12).setConstant(q.accel_bias_psd);
  }
  if (qc.size() > 15) {
    qc.segment<3>(15).setConstant(q.gyro_scale_psd);
    qc.segment<3>(18).setConstant(q.accel_scale_psd);
  }
}

SensorCorrection sensorStatesOf(const filters::StateVector& x) {
  SensorCorrection c;
  if (x.size() > 9) {
    c.gyro_bias = x.segment<3>(9);
    c.accel_bias = x.segment<3>(12);
  }
  if (x.size() > 15) {
    c.gyro_scale = x.segment<3>(15);
    c.accel_scale = x.segment<3>(18);
  }
  return c;
}

}  // namespace imanav::fusion
