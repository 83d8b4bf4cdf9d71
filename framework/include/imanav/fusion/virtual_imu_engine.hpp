#pragma once
// Baseline "virtual IMU": the array fused at the sensor level (VirtualImu)
// followed by the single GNSS/INS filter (SingleImuEngine) with the noise of
// a mean of N IMUs (variance / N).
#include <span>

#include "imanav/fusion/single_imu_engine.hpp"
#include "imanav/fusion/virtual_imu.hpp"

namespace imanav::fusion {

class VirtualImuEngine {
 public:
  // single.noise_scale is set to 1/imu_count (equal weights).
  VirtualImuEngine(VirtualImuConfig array, SingleImuConfig single);

  void initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma = std::nullopt) {
    engine_.initialize(initial, sigma);
  }
  nav::StrapdownStatus addImu(std::span<const nav::ImuMeasurement> samples);
  GnssDecision addGnss(const nav::GnssMeasurement& fix) { return engine_.addGnss(fix); }

  const nav::NavState& solution() const { return engine_.solution(); }
  const nav::ImuMeasurement& lastVirtualSample() const { return last_; }
  const SingleImuEngine& engine() const { return engine_; }

 private:
  VirtualImu fuser_;
  SingleImuEngine engine_;
  nav::ImuMeasurement last_;
};

}  // namespace imanav::fusion
