#pragma once
// Baseline: GPS-aided single IMU, the standard loosely coupled closed-loop
// error-state GNSS/INS (9 states eq. 2, process eq. 3, GNSS velocity and
// position measurement as eq. 26 with the attitude columns; with sensor
// states 15 or 21, GnssInsFilter). After every accepted fix the error is fed
// back into the mechanization and the sensor correction, and zeroed.
#include <memory>
#include <optional>

#include "imanav/fusion/filter_factory.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/fusion/vehicle_constraints.hpp"
#include "imanav/nav/alignment.hpp"
#include "imanav/nav/imu_error_model.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/strapdown.hpp"

namespace imanav::fusion {

struct SingleImuConfig {
  nav::ImuNoiseModel imu_noise;  // of this IMU (Q derived from it)
  double noise_scale = 1.0;      // variance scale of imu_noise for Q (1/N for a mean of N IMUs)
  double bias_window = 10.0;     // s (process_noise.hpp; without sensor states only)
  GnssInsConfig filter;          // noise (and the sensor states' rates) filled in by the engine
  FilterFactory filter_factory;  // must be set
  std::optional<nav::ImuDeterministicErrors> calibration;  // unset: data already calibrated
  // Set: without initialize(), the engine aligns itself from its samples and
  // fixes (nav/alignment.hpp) and starts at the end of the alignment with its
  // uncertainty and gyro bias, its position (the fix's, the antenna's) moved
  // to the IMU by filter.lever_arm. Unset: samples before initialize() are ignored.
  std::optional<nav::AlignmentConfig> alignment;
  // Set: ZUPT and/or NHC pseudo-measurements (vehicle_constraints.hpp) after
  // every IMU epoch's predict, fed back like an accepted fix. Unset: none.
  std::optional<VehicleConstraintsConfig> vehicle;
};

class SingleImuEngine {
 public:
  explicit SingleImuEngine(SingleImuConfig config);

  // The initial state; P(0) from the filter config, or from sigma when given.
  void initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma = std::nullopt);
  nav::StrapdownStatus addImu(const nav::ImuMeasurement& sample);
  GnssDecision addGnss(const nav::GnssMeasurement& fix);

  bool initialized() const { return strapdown_.initialized(); }
  // What the alignment did, once it has initialised the engine.
  const std::optional<nav::AlignmentResult>& alignment() const { return aligned_; }
  // The alignment under way (null once it has completed, or without config().alignment).
  const nav::InitialAlignment* aligner() const { return aligner_ ? &*aligner_ : nullptr; }

  const nav::NavState& solution() const { return strapdown_.state(); }
  const GnssInsFilter& filter() const { return filter_; }
  const GnssDecision& lastGnssDecision() const { return last_gnss_; }
  // The sensor errors removed from every sample (alignment gyro bias, then
  // the sensor states' estimates).
  const SensorCorrection& sensorCorrection() const { return correction_; }
  // The vehicle constraints (null without config().vehicle) and what the
  // last IMU epoch did with them.
  const VehicleConstraints* vehicleConstraints() const { return vehicle_ ? &*vehicle_ : nullptr; }
  const VehicleConstraintStep& lastConstraintStep() const { return last_constraint_; }

 private:
  void processGnss(const nav::GnssMeasurement& fix);
  // Closed loop: the filter's error into the mechanization and the sensor correction, then zeroed.
  void feedBack();
  void startFromAlignment();

  SingleImuConfig config_;
  nav::Strapdown strapdown_;
  std::optional<nav::ImuCalibrator> calibrator_;
  std::optional<nav::InitialAlignment> aligner_;
  std::optional<nav::AlignmentResult> aligned_;
  nav::ImuMeasurement last_sample_;     // calibrated, for priming after the alignment
  SensorCorrection correction_;         // removed from every calibrated sample
  Eigen::Vector3d last_rate_ = Eigen::Vector3d::Zero();  // compensated, of the last epoch
  GnssInsFilter filter_;
  nav::NavState prev_;
  GnssDecision last_gnss_;
  std::optional<VehicleConstraints> vehicle_;
  VehicleConstraintStep last_constraint_;
  nav::GnssMeasurement pending_;
  bool has_pending_ = false;
  bool primed_ = false;
};

}  // namespace imanav::fusion
