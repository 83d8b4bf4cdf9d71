#include "imanav/fusion/local_filter.hpp"

#include <cmath>
#include <stdexcept>

#include "imanav/nav/earth.hpp"

namespace imanav::fusion {
namespace {

int stateDim(const LocalFilterConfig& c) { return 9 + sensorStateCount(c.sensors.states); }

filters::StateMatrix initialCovariance(const LocalFilterConfig& c, const Eigen::Vector3d& llh) {
  const double rm = nav::meridianRadius(llh.x()) + llh.z();
  const double rn = (nav::normalRadius(llh.x()) + llh.z()) * std::cos(llh.x());
  const int n = stateDim(c);
  filters::StateVector d(n);
  const double a = c.initial_attitude_sigma, v = c.initial_velocity_sigma, p = c.initial_position_sigma;
  d.head<9>() << a * a, a * a, a * a, v * v, v * v, v * v, p * p / (rm * rm), p * p / (rn * rn), p * p;
  setSensorVariances(c.sensors, d);
  return d.asDiagonal();
}

}  // namespace

LocalFilter::LocalFilter(int imu_index, const LocalFilterConfig& config, std::unique_ptr<filters::Filter> filter)
    : imu_(imu_index),
      config_(config),
      dim_(stateDim(config)),
      filter_(std::move(filter)),
      process_(dim_, config.sensors.model),
      measurement_(filters::MeasVector::Ones(9)),
      measurement_sensors_(filters::MeasJacobian::Zero(9, dim_)),
      r_(9, 9),
      qc_(dim_) {
  if (!filter_) throw std::invalid_argument("LocalFilter: null filter");
  const double a = config.attitude_sigma, v = config.velocity_sigma, p = config.position_sigma;
  filters::MeasVector rd(9);
  rd << a * a, a * a, a * a, v * v, v * v, v * v, p * p, p * p, p * p;
  r_ = rd.asDiagonal();
  const ProcessNoise& q = config.noise;
  const double g = q.gyro_psd, f = q.accel_psd;
  qc_.head<9>() << g, g, g, f, f, f, 0.0, 0.0, 0.0;
  setSensorNoise(q, qc_);
}

filters::FilterStatus LocalFilter::reset(const Eigen::Vector3d& llh, const Vector9d& x0) {
  z_.setZero();
  filters::StateVector x = filters::StateVector::Zero(dim_);
  x.head<9>() = x0;
  return filter_->reset(x, initialCovariance(config_, llh));  // eq. (8)
}

filters::FilterStatus LocalFilter::recentre(const Eigen::Vector3d& llh) {
  if (dim_ == 9) return reset(llh);
  z_.setZero();
  const int s = dim_ - 9;
  filters::StateVector x = filters::StateVector::Zero(dim_);
  x.tail(s) = filter_->state().tail(s);
  filters::StateMatrix P = initialCovariance(config_, llh);
  P.bottomRightCorner(s, s) = filter_->covariance().bottomRightCorner(s, s);
  return filter_->reset(x, P);
}

filters::FilterStatus LocalFilter::predict(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end,
                                           double dt) {
  process_.setContext(start, end);
  const filters::StateMatrix Q = discreteProcessNoise(process_.continuousJacobian(), qc_, dt);
  return filter_->predict(process_, Q, dt);  // eqs. (9)-(12)
}

LocalUpdate LocalFilter::update(const nav::NavState& nav_s, const nav::NavState& nav_ref) {
  // eq. (7): Z_s = H_s X_s with X_s = nav_s minus nav_ref.
  const Vector9d h = nav::measurementDiagonalLocal(nav_ref.llh.x(), nav_ref.llh.z());
  z_ = h.cwiseProduct(errorState(nav_s, nav_ref));
  LocalUpdate out;
  if (dim_ == 9) {
    measurement_.setDiagonal(h);
    out.status = filter_->update(measurement_, z_, r_);  // eqs. (13)-(20)
  } else {
    filters::MeasJacobian H = filters::MeasJacobian::Zero(9, dim_);
    H.leftCols<9>() = h.asDiagonal();
    measurement_sensors_.setH(H);
    out.status = filter_->update(measurement_sensors_, z_, r_);  // eqs. (13)-(20), sensor columns 0
  }
  if (out.status.ok()) out.nis = filter_->lastNis();
  return out;
}

Vector9d LocalFilter::estimate() const {
  const filters::StateVector& x = filter_->state();
  return x.size() >= 9 ? Vector9d(x.head<9>()) : Vector9d::Zero();
}

SensorCorrection LocalFilter::sensorEstimate() const { return sensorStatesOf(filter_->state()); }

}  // namespace imanav::fusion
