#include "imanav/fusion/vehicle_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "imanav/filters/chi_square.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::fusion {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("VehicleConstraintsConfig: ") + what);
}

void validate(const VehicleConstraintsConfig& c, int dim) {
  const StandstillConfig& s = c.standstill;
  if (c.zupt) {
    require(s.window > 0.0 && std::isfinite(s.window), "standstill window must be > 0");
    require(s.accel_std_max >= 0.0 && s.accel_mean_tolerance >= 0.0 && s.gyro_rms_max >= 0.0,
            "standstill thresholds must be >= 0");
    require(s.max_samples >= 2, "standstill max_samples must be >= 2");
    require(c.zupt_velocity_sigma > 0.0, "zupt_velocity_sigma must be > 0");
    require(c.zupt_period >= 0.0, "zupt_period must be >= 0");
    require(c.zupt_max_speed >= 0.0, "zupt_max_speed must be >= 0");
  }
  if (c.nhc) {
    if (dim < 9)
      throw std::invalid_argument(
          "VehicleConstraintsConfig: the non-holonomic constraint needs the attitude states (9, 15 or 21), the "
          "filter has " + std::to_string(dim));
    require(c.nhc_sigma > 0.0, "nhc_sigma must be > 0");
    require(c.nhc_period >= 0.0, "nhc_period must be >= 0");
    require(c.nhc_min_speed >= 0.0, "nhc_min_speed must be >= 0");
    require(c.nhc_max_turn_rate > 0.0, "nhc_max_turn_rate must be > 0");
    require(c.nhc_lever_arm.allFinite(), "nhc_lever_arm must be finite");
  }
  require(c.zupt_gate_probability >= 0.0 && c.zupt_gate_probability < 1.0, "zupt_gate_probability must be in [0, 1)");
  require(c.nhc_gate_probability >= 0.0 && c.nhc_gate_probability < 1.0, "nhc_gate_probability must be in [0, 1)");
}

double gateThreshold(double probability, int m) {
  return probability > 0.0 ? filters::chiSquareQuantile(probability, m) : INFINITY;
}

// Offset of dV in the error state: after phi with attitude, first without (eq. 24).
int velocityOffset(int dim) { return dim >= 9 ? 3 : 0; }

}  // namespace

StandstillDetector::StandstillDetector(const StandstillConfig& config)
    : config_(config), capacity_(std::max(config.max_samples, 2)), buffer_(static_cast<std::size_t>(capacity_)) {}

void StandstillDetector::reset() {
  head_ = size_ = 0;
  standstill_ = false;
  accel_std_ = accel_mean_dev_ = gyro_rms_ = 0.0;
}

bool StandstillDetector::add(const nav::ImuMeasurement& m, double gravity) {
  if (!m.accel.allFinite() || !m.gyro.allFinite() || !std::isfinite(gravity)) {
    reset();
    return false;
  }
  // A sample out of order or after a gap longer than the window starts anew.
  if (size_ > 0) {
    const Timestamp newest = at(size_ - 1).t;
    if (m.t <= newest || toSeconds(m.t - newest) > config_.window) reset();
  }
  if (size_ == capacity_) {
    head_ = (head_ + 1) % capacity_;
    --size_;
  }
  buffer_[static_cast<std::size_t>((head_ + size_) % capacity_)] = Sample{m.t, m.accel.norm(), m.gyro.squaredNorm()};
  ++size_;
  // Keep the shortest run of samples spanning the window.
  while (size_ >= 2 && toSeconds(m.t - at(1).t) >= config_.window) {
    head_ = (head_ + 1) % capacity_;
    --size_;
  }
  if (toSeconds(m.t - at(0).t) < config_.window) {
    standstill_ = false;
    return false;
  }
  // Mean and standard deviation of |f| (about g, to keep the digits), rms of |w|.
  double sum = 0.0, sum2 = 0.0, w2 = 0.0;
  for (int i = 0; i < size_; ++i) {
    const Sample& s = at(i);
    const double d = s.accel_norm - gravity;
    sum += d;
    sum2 += d * d;
    w2 += s.gyro_norm2;
  }
  const double n = static_cast<double>(size_);
  const double mean = sum / n;
  accel_mean_dev_ = std::abs(mean);
  accel_std_ = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  gyro_rms_ = std::sqrt(w2 / n);
  standstill_ = accel_std_ <= config_.accel_std_max && accel_mean_dev_ <= config_.accel_mean_tolerance &&
                gyro_rms_ <= config_.gyro_rms_max;
  return standstill_;
}

void zuptMeasurement(const nav::NavState& nominal, int dim, double sigma, ConstraintMeasurement& out) {
  // z = V^n_est - 0 = dV, H = [0 | I | 0], R = sigma^2 I (computed minus true).
  const int o = velocityOffset(dim);
  out.z = nominal.vel_enu;
  out.H.setZero(3, dim);
  out.H.block<3, 3>(0, o).setIdentity();
  out.R = filters::MeasMatrix::Identity(3, 3) * (sigma * sigma);
}

Eigen::Vector3d vehicleVelocity(const nav::NavState& nominal, const Eigen::Vector3d& w_ib_b,
                                const Eigen::Matrix3d& c_bv, const Eigen::Vector3d& lever_arm) {
  // v^v = C_b^v (C_n^b V^n + w x l).
  const Eigen::Matrix3d c_nb = nominal.q_nb.toRotationMatrix().transpose();
  return c_bv * (c_nb * nominal.vel_enu + w_ib_b.cross(lever_arm));
}

void nhcMeasurement(const nav::NavState& nominal, const Eigen::Vector3d& w_ib_b, const Eigen::Matrix3d& c_bv,
                    const Eigen::Vector3d& lever_arm, int dim, double sigma, ConstraintMeasurement& out) {
  if (dim < 9) throw std::invalid_argument("nhcMeasurement: the attitude states are needed (dim >= 9)");
  const Eigen::Matrix3d c_nb = nominal.q_nb.toRotationMatrix().transpose();
  const Eigen::Matrix3d a = c_bv * c_nb;
  const Eigen::Vector3d v_v = c_bv * (c_nb * nominal.vel_enu + w_ib_b.cross(lever_arm));
  // d v^v = -C_b^v C_n^b [V x] phi + C_b^v C_n^b dV - C_b^v [l x] (eps + diag(w) dK_G).
  const Eigen::Matrix3d h_att = -a * nav::skew(nominal.vel_enu);
  const Eigen::Matrix3d h_gyro = -c_bv * nav::skew(lever_arm);
  const bool lever = !lever_arm.isZero();
  constexpr int kRows[2] = {0, 2};  // lateral (right), vertical (up)
  out.z.resize(2);
  out.H.setZero(2, dim);
  for (int k = 0; k < 2; ++k) {
    const int r = kRows[k];
    out.z(k) = v_v(r);
    out.H.block<1, 3>(k, 0) = h_att.row(r);
    out.H.block<1, 3>(k, 3) = a.row(r);
    if (lever && dim > 9) out.H.block<1, 3>(k, 9) = h_gyro.row(r);
    if (lever && dim > 15) out.H.block<1, 3>(k, 15) = h_gyro.row(r) * w_ib_b.asDiagonal();
  }
  out.R = filters::MeasMatrix::Identity(2, 2) * (sigma * sigma);
}

VehicleConstraints::VehicleConstraints(const VehicleConstraintsConfig& config, int state_dim)
    : config_(config),
      dim_(state_dim),
      c_bv_(nav::dcmFromEuler(nav::EulerTrig(config.mounting))),
      detector_(config.zupt ? config.standstill : StandstillConfig{.max_samples = 2}) {
  validate(config_, dim_);
  zupt_threshold_ = gateThreshold(config_.zupt_gate_probability, 3);
  nhc_threshold_ = gateThreshold(config_.nhc_gate_probability, 2);
  meas_.z.setZero(3);
  meas_.H.setZero(3, dim_);
  meas_.R.setZero(3, 3);
}

void VehicleConstraints::reset() {
  detector_.reset();
  counts_ = VehicleConstraintCounts{};
  zupt_active_ = false;
  last_zupt_.reset();
  last_nhc_.reset();
}

bool VehicleConstraints::due(Timestamp t, const std::optional<Timestamp>& last, double period) {
  constexpr double kJitter = 1e-6;  // s: a period of whole IMU intervals is due at its epoch
  return !last || toSeconds(t - *last) >= period - kJitter;
}

bool VehicleConstraints::update(GnssInsFilter& filter, double threshold, VehicleConstraintStep& step,
                                std::uint64_t& count, std::uint64_t& gated) {
  const filters::MeasJacobian& H = meas_.H;
  const filters::FilterStatus propagated = filter.completePrediction();
  if (!propagated.ok()) {
    step.failed = true;
    step.status = propagated;
    ++counts_.failed_updates;
    return false;
  }
  if (std::isfinite(threshold)) {
    // NIS = nu^T S^-1 nu, nu = z - H X, S = H P H^T + R (the predicted innovation).
    const filters::MeasVector nu = meas_.z - H * filter.filter().state();
    const filters::MeasMatrix S = H * filter.covariance() * H.transpose() + meas_.R;
    const Eigen::LLT<filters::MeasMatrix> llt(S);
    step.nis = llt.info() == Eigen::Success ? nu.dot(llt.solve(nu)) : NAN;
    if (step.nis > threshold) {
      step.gated = true;
      ++gated;
      return false;
    }
  }
  const filters::FilterStatus st = filter.updateLinear(H, meas_.z, meas_.R);
  if (!st.ok()) {
    step.failed = true;
    step.status = st;
    ++counts_.failed_updates;
    return false;
  }
  ++count;
  return true;
}

VehicleConstraintStep VehicleConstraints::apply(GnssInsFilter& filter, const nav::NavState& nominal,
                                                const nav::ImuMeasurement& m, const Eigen::Vector3d& raw_accel) {
  VehicleConstraintStep step;
  step.t = nominal.t;
  if (config_.zupt) {
    const double g = nav::normalGravity(nominal.llh.x(), nominal.llh.z());
    nav::ImuMeasurement d = m;
    d.accel = raw_accel;
    const bool still = detector_.add(d, g) && nominal.vel_enu.norm() <= config_.zupt_max_speed;
    if (still != zupt_active_) {
      step.standstill_started = still;
      step.standstill_ended = !still;
      if (still) ++counts_.standstills;
      zupt_active_ = still;
    }
    if (still) {
      if (due(nominal.t, last_zupt_, config_.zupt_period)) {
        last_zupt_ = nominal.t;
        zuptMeasurement(nominal, dim_, config_.zupt_velocity_sigma, meas_);
        step.zupt = update(filter, zupt_threshold_, step, counts_.zupt_updates, counts_.zupt_gated);
      }
      return step;  // standing: no NHC
    }
  }
  if (config_.nhc && nominal.vel_enu.norm() > config_.nhc_min_speed && m.gyro.norm() < config_.nhc_max_turn_rate &&
      due(nominal.t, last_nhc_, config_.nhc_period)) {
    last_nhc_ = nominal.t;
    nhcMeasurement(nominal, m.gyro, c_bv_, config_.nhc_lever_arm, dim_, config_.nhc_sigma, meas_);
    step.nhc = update(filter, nhc_threshold_, step, counts_.nhc_updates, counts_.nhc_gated);
  }
  return step;
}

}  // namespace imanav::fusion
