#include "imanav/fusion/three_layer_config.hpp"

#include <cmath>

namespace imanav::fusion {

const char* toString(Interpretation i) {
  return i == Interpretation::kFaithful ? "faithful" : "closed_loop";
}

const char* ThreeLayerConfig::validate() const {
  if (imu_count < 2 || imu_count > kMaxImus) return "imu_count must be in [2, 64]";
  if (reference_imu < 0 || reference_imu >= imu_count) return "reference_imu out of range";
  if (!calibration.empty() && static_cast<int>(calibration.size()) != imu_count)
    return "calibration must be empty or have one entry per IMU";
  if (!local_filter || !joint_filter) return "filter factories must be set";
  if (!(local_bias_window >= 0.0) || !(joint_bias_window >= 0.0)) return "bias windows must be >= 0";
  if (!(recentre_period > 0.0)) return "recentre_period must be > 0";
  if (joint.sensors.states != SensorStates::kNone && interpretation != Interpretation::kClosedLoop)
    return "sensor error states in layer 3 need the closed-loop interpretation (error_states: navigation for faithful)";
  if (!(joint.propagation_interval >= 0.0) || joint.propagation_interval > 1.0)
    return "covariance_interval must be in [0, 1] s";
  if (joint.propagation_interval > 0.0 && interpretation != Interpretation::kClosedLoop)
    return "covariance_interval > 0 needs the closed-loop interpretation: the faithful one outputs the error state at every epoch";
  return "";
}

LocalLayerConfig ThreeLayerConfig::localLayer() const {
  return LocalLayerConfig{imu_noise, local_bias_window, withRelativeBiases(local, joint.sensors)};
}

LocalFilterConfig withRelativeBiases(LocalFilterConfig local, const SensorStateConfig& joint) {
  if (joint.states == SensorStates::kNone || local.sensors.states != SensorStates::kNone) return local;
  SensorStateConfig& r = local.sensors;
  r = joint;
  r.states = SensorStates::kBiases;
  r.initial_gyro_bias_sigma *= std::sqrt(2.0);
  r.initial_accel_bias_sigma *= std::sqrt(2.0);
  return local;
}

CompensationLayerConfig ThreeLayerConfig::compensationLayer() const {
  return {imu_count, reference_imu, compensation, fault, switch_reference};
}

JointLayerConfig ThreeLayerConfig::jointLayer() const {
  return {imu_count, imu_noise, joint_bias_window, joint, interpretation == Interpretation::kClosedLoop, recentre_period};
}

ThreeLayerConfig faithfulConfig(const nav::ImuNoiseModel& noise, int imu_count) {
  ThreeLayerConfig c;
  c.interpretation = Interpretation::kFaithful;
  c.imu_count = imu_count;
  c.imu_noise = noise;
  c.compensation = {Eq22Mode::kAsPrinted, OffsetMode::kHoldRaw};
  c.joint.estimate_attitude = false;  // eq. (24)
  // Literally Z' = Y*_IMA - Y_GPS = Y_IMA hat - mean_i Y_IMU_i: the GNSS
  // cancels, so a GNSS innovation gate has nothing to test (it only rejects
  // the growing reference-minus-mean term). Off in the faithful reading.
  c.joint.gate.enabled = false;
  return c;
}

ThreeLayerConfig closedLoopConfig(const nav::ImuNoiseModel& noise, int imu_count) {
  ThreeLayerConfig c;
  c.interpretation = Interpretation::kClosedLoop;
  c.imu_count = imu_count;
  c.imu_noise = noise;
  c.compensation = {Eq22Mode::kCentroid, OffsetMode::kFeedback};
  c.joint.estimate_attitude = true;
  return c;
}

}  // namespace imanav::fusion
