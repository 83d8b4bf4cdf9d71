#include "imanav/fusion/local_filter.hpp"

#include <cmath>
#include <stdexcept>

#include "imanav/nav/earth.hpp"

namespace imanav::fusion {
namespace {

filters::StateMatrix initialCovariance(const LocalFilterConfig& c, const Eigen::Vector3d& llh) {
  const double rm = nav::meridianRadius(llh.x()) + llh.z();
  const double rn = (nav::normalRadius(llh.x()) + llh.z()) * std::cos(llh.x());
  filters::StateVector d(9);
  const double a = c.initial_attitude_sigma, v = c.initial_velocity_sigma, p = c.initial_position_sigma;
  d << a * a, a * a, a * a, v * v, v * v, v * v, p * p / (rm * rm), p * p / (rn * rn), p * p;
  return d.asDiagonal();
}

}  // namespace

LocalFilter::LocalFilter(int imu_index, const LocalFilterConfig& config, std::unique_ptr<filters::Filter> filter)
    : imu_(imu_index),
      config_(config),
      filter_(std::move(filter)),
      measurement_(filters::MeasVector::Ones(9)),
      r_(9, 9),
      qc_(9) {
  if (!filter_) throw std::invalid_argument("LocalFilter: null filter");
  const double a = config.attitude_sigma, v = config.velocity_sigma, p = config.position_sigma;
  filters::MeasVector rd(9);
  rd << a * a, a * a, a * a, v * v, v * v, v * v, p * p, p * p, p * p;
  r_ = rd.asDiagonal();
  const double g = config.noise.gyro_psd, f = config.noise.accel_psd;
  qc_ << g, g, g, f, f, f, 0.0, 0.0, 0.0;
}

filters::FilterStatus LocalFilter::reset(const Eigen::Vector3d& llh, const Vector9d& x0) {
  z_.setZero();
  return filter_->reset(filters::StateVector(x0), initialCovariance(config_, llh));  // eq. (8)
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
  measurement_.setDiagonal(h);
  LocalUpdate out;
  out.status = filter_->update(measurement_, z_, r_);  // eqs. (13)-(20)
  if (out.status.ok()) out.nis = filter_->lastNis();
  return out;
}

Vector9d LocalFilter::estimate() const {
  const filters::StateVector& x = filter_->state();
  return x.size() == 9 ? Vector9d(x.head<9>()) : Vector9d::Zero();
}

}  // namespace imanav::fusion
