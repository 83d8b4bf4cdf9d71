#pragma once
// Baseline: GPS-aided single IMU, the standard loosely coupled closed-loop
// error-state GNSS/INS (9 states eq. 2, process eq. 3, GNSS velocity and
// position measurement as eq. 26 with the attitude columns). After every
// accepted fix the error is fed back into the mechanization and zeroed.
#include <memory>
#include <optional>

#include "imanav/fusion/filter_factory.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/strapdown.hpp"

namespace imanav::fusion {

struct SingleImuConfig {
  nav::ImuNoiseModel imu_noise;  // of this IMU (Q derived from it)
  double noise_scale = 1.0;      // variance scale of imu_noise for Q (1/N for a mean of N IMUs)
  double bias_window = 10.0;     // s (process_noise.hpp)
  GnssInsConfig filter;          // noise filled in by the engine
  FilterFactory filter_factory;  // must be set
  std::optional<nav::ImuDeterministicErrors> calibration;  // unset: data already calibrated
};

class SingleImuEngine {
 public:
  explicit SingleImuEngine(SingleImuConfig config);

  void initialize(const nav::NavState& initial);
  nav::StrapdownStatus addImu(const nav::ImuMeasurement& sample);
  GnssDecision addGnss(const nav::GnssMeasurement& fix);

  const nav::NavState& solution() const { return strapdown_.state(); }
  const GnssInsFilter& filter() const { return filter_; }
  const GnssDecision& lastGnssDecision() const { return last_gnss_; }

 private:
  void processGnss(const nav::GnssMeasurement& fix);

  SingleImuConfig config_;
  nav::Strapdown strapdown_;
  std::optional<nav::ImuCalibrator> calibrator_;
  GnssInsFilter filter_;
  nav::NavState prev_;
  GnssDecision last_gnss_;
  nav::GnssMeasurement pending_;
  bool has_pending_ = false;
  bool primed_ = false;
};

}  // namespace imanav::fusion
