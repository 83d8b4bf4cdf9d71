#include "imanav/fusion/virtual_imu_engine.hpp"

namespace imanav::fusion {
namespace {

SingleImuConfig scaled(SingleImuConfig c, int n) {
  c.noise_scale = 1.0 / n;  // mean of n identical IMUs (also the variance of their mean bias)
  c.calibration.reset();     // the array data are calibrated upstream
  return c;
}

}  // namespace

VirtualImuEngine::VirtualImuEngine(VirtualImuConfig array, SingleImuConfig single)
    : fuser_(array), engine_(scaled(std::move(single), array.imu_count)) {}

nav::StrapdownStatus VirtualImuEngine::addImu(std::span<const nav::ImuMeasurement> samples) {
  last_ = fuser_.fuse(samples);
  return engine_.addImu(last_);
}

}  // namespace imanav::fusion
