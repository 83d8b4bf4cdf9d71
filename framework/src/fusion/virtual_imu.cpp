#include "imanav/fusion/virtual_imu.hpp"

#include <stdexcept>

namespace imanav::fusion {
namespace {

void checkSize(std::size_t size, int n, const char* what) {
  if (size != 0 && static_cast<int>(size) != n)
    throw std::invalid_argument(std::string("VirtualImuConfig: ") + what + " must be empty or have imu_count entries");
}

}  // namespace

VirtualImu::VirtualImu(VirtualImuConfig config) : config_(std::move(config)) {
  const int n = config_.imu_count;
  if (n < 1) throw std::invalid_argument("VirtualImuConfig: imu_count must be >= 1");
  checkSize(config_.rotation_from_reference.size(), n, "rotation_from_reference");
  checkSize(config_.lever_arm.size(), n, "lever_arm");
  checkSize(config_.gyro_weight.size(), n, "gyro_weight");
  checkSize(config_.accel_weight.size(), n, "accel_weight");
  if (config_.rotation_from_reference.empty()) config_.rotation_from_reference.assign(n, Eigen::Matrix3d::Identity());
  if (config_.lever_arm.empty()) config_.lever_arm.assign(n, Eigen::Vector3d::Zero());
  if (config_.gyro_weight.empty()) config_.gyro_weight.assign(n, 1.0);
  if (config_.accel_weight.empty()) config_.accel_weight.assign(n, 1.0);
  for (int i = 0; i < n; ++i) {
    if (!(config_.gyro_weight[i] > 0.0) || !(config_.accel_weight[i] > 0.0))
      throw std::invalid_argument("VirtualImuConfig: weights must be > 0");
    has_lever_ = has_lever_ || config_.lever_arm[i].squaredNorm() > 0.0;
  }
}

nav::ImuMeasurement VirtualImu::fuse(std::span<const nav::ImuMeasurement> samples, const bool* included) {
  const int n = config_.imu_count;
  nav::ImuMeasurement out;
  out.t = samples.empty() ? 0 : samples[0].t;
  double wg = 0.0;
  for (int i = 0; i < n && i < static_cast<int>(samples.size()); ++i) {
    if (included && !included[i]) continue;
    const double w = config_.gyro_weight[i];
    out.gyro += w * (config_.rotation_from_reference[i].transpose() * samples[i].gyro);
    wg += w;
  }
  if (wg > 0.0) out.gyro /= wg;
  Eigen::Vector3d rate_dot = Eigen::Vector3d::Zero();
  if (has_lever_ && has_prev_ && out.t > prev_t_) rate_dot = (out.gyro - prev_rate_) / toSeconds(out.t - prev_t_);
  double wa = 0.0;
  for (int i = 0; i < n && i < static_cast<int>(samples.size()); ++i) {
    if (included && !included[i]) continue;
    const double w = config_.accel_weight[i];
    const Eigen::Vector3d& r = config_.lever_arm[i];
    const Eigen::Vector3d f = config_.rotation_from_reference[i].transpose() * samples[i].accel;
    out.accel += w * (f - rate_dot.cross(r) - out.gyro.cross(out.gyro.cross(r)));
    wa += w;
  }
  if (wa > 0.0) out.accel /= wa;
  prev_rate_ = out.gyro;
  prev_t_ = out.t;
  has_prev_ = true;
  return out;
}

}  // namespace imanav::fusion
