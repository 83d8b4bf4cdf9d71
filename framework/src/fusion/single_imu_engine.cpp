#include "imanav/fusion/single_imu_engine.hpp"

#include <cstdio>
#include <stdexcept>

namespace imanav::fusion {
namespace {

SingleImuConfig prepared(SingleImuConfig c) {
  if (!c.filter_factory) throw std::invalid_argument("SingleImuConfig: filter_factory must be set");
  if (!(c.noise_scale > 0.0)) throw std::invalid_argument("SingleImuConfig: noise_scale must be > 0");
  if (c.filter.sensors.states == SensorStates::kNone) {
    c.filter.noise = processNoiseFrom(c.imu_noise, c.bias_window, c.noise_scale);
  } else {
    c.filter.noise = processNoiseWithSensorStates(c.imu_noise, c.filter.sensors.scale_noise, c.noise_scale);
    c.filter.sensors.model = sensorStateModel(c.imu_noise);
  }
  return c;
}

}  // namespace

SingleImuEngine::SingleImuEngine(SingleImuConfig config)
    : config_(prepared(std::move(config))), filter_(config_.filter, config_.filter_factory()) {
  if (config_.calibration) calibrator_.emplace(*config_.calibration);
  if (config_.alignment) aligner_.emplace(*config_.alignment);
  if (config_.vehicle && config_.vehicle->any()) vehicle_.emplace(*config_.vehicle, filter_.dim());
}

void SingleImuEngine::initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma) {
  strapdown_.initialize(initial);
  if (sigma) {
    filter_.reset(initial.llh, *sigma);
  } else {
    filter_.reset(initial.llh);
  }
  prev_ = initial;
  correction_ = SensorCorrection{};
  last_gnss_ = GnssDecision{};
  if (vehicle_) vehicle_->reset();
  last_constraint_ = VehicleConstraintStep{};
  has_pending_ = false;
  primed_ = false;
  aligner_.reset();
}

nav::StrapdownStatus SingleImuEngine::addImu(const nav::ImuMeasurement& raw) {
  last_constraint_ = VehicleConstraintStep{};
  nav::ImuMeasurement m = calibrator_ ? calibrator_->apply(raw) : raw;
  if (aligner_) {
    aligner_->addImu(m);
    last_sample_ = m;
    return nav::StrapdownStatus::kNotInitialized;
  }
  const Eigen::Vector3d calibrated_accel = m.accel;
  m = correction_.apply(m);
  last_rate_ = m.gyro;
  prev_ = strapdown_.state();
  const nav::StrapdownStatus st = strapdown_.update(m);
  if (st == nav::StrapdownStatus::kPrimed) primed_ = true;
  if (st != nav::StrapdownStatus::kUpdated) return st;
  const double dt = toSeconds(strapdown_.state().t - prev_.t);
  filter_.predict(prev_, strapdown_.state(), m, dt);  // eqs. (3), (6)
  if (has_pending_ && pending_.t <= strapdown_.state().t) {
    has_pending_ = false;
    processGnss(pending_);
  }
  if (vehicle_) {
    last_constraint_ = vehicle_->apply(filter_, strapdown_.state(), m, calibrated_accel);
    if (last_constraint_.applied()) feedBack();
  }
  return st;
}

GnssDecision SingleImuEngine::addGnss(const nav::GnssMeasurement& fix) {
  GnssDecision d;
  d.t = fix.t;
  if (aligner_) {
    aligner_->addGnss(fix);
    d.verdict = GnssVerdict::kNotReady;
    std::snprintf(d.reason.data(), d.reason.size(), "used by the initial alignment");
    if (aligner_->done()) startFromAlignment();
    last_gnss_ = d;
    return d;
  }
  if (!primed_) {
    d.verdict = GnssVerdict::kNotReady;
    std::snprintf(d.reason.data(), d.reason.size(), "mechanization not primed");
    last_gnss_ = d;
    return d;
  }
  if (fix.t > strapdown_.state().t) {
    pending_ = fix;
    has_pending_ = true;
    d.verdict = GnssVerdict::kPending;
    std::snprintf(d.reason.data(), d.reason.size(), "held until the IMU epoch of the fix");
    return d;
  }
  processGnss(fix);
  return last_gnss_;
}

void SingleImuEngine::startFromAlignment() {
  const nav::AlignmentResult result = nav::atImu(aligner_->result(), config_.filter.lever_arm);
  initialize(result.state, InitialUncertainty{result.attitude_sigma, result.velocity_sigma, result.position_sigma});
  correction_.gyro_bias = result.gyro_bias;
  aligned_ = result;
  const nav::ImuMeasurement prime = correction_.apply(last_sample_);  // the sample at the initial state's time
  if (strapdown_.update(prime) == nav::StrapdownStatus::kPrimed) primed_ = true;
}

void SingleImuEngine::processGnss(const nav::GnssMeasurement& fix) {
  last_gnss_ = filter_.update(strapdown_.state(), fix, last_rate_);
  if (last_gnss_.verdict != GnssVerdict::kAccepted) return;
  feedBack();
}

void SingleImuEngine::feedBack() {
  const Vector9d x = filter_.error();
  strapdown_.applyCorrection(x.head<3>(), x.segment<3>(3), x.tail<3>());
  if (filter_.sensorStates() > 0) correction_.absorb(filter_.sensorError());
  filter_.clearError();
}

}  // namespace imanav::fusion
