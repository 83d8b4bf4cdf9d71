#include "imanav/fusion/gnss_ins_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::fusion {
namespace {

constexpr double kGravity = 9.80665;

GnssDecision decision(const nav::GnssMeasurement& fix, GnssVerdict v, const char* fmt, const char* arg = "") {
  GnssDecision d;
  d.t = fix.t;
  d.verdict = v;
  std::snprintf(d.reason.data(), d.reason.size(), fmt, arg);
  return d;
}

int stateDim(const GnssInsConfig& c) {
  if (!c.estimate_attitude) {
    if (c.sensors.states != SensorStates::kNone)
      throw std::invalid_argument("GnssInsFilter: sensor error states need the attitude states");
    return 6;
  }
  return 9 + sensorStateCount(c.sensors.states);
}

}  // namespace

GnssInsFilter::GnssInsFilter(const GnssInsConfig& config, std::unique_ptr<filters::Filter> filter)
    : config_(config),
      dim_(stateDim(config)),
      filter_(std::move(filter)),
      process_(dim_, config.sensors.model),
      measurement_(filters::MeasJacobian::Zero(6, dim_)),
      qc_(dim_),
      gate_(config.gate) {
  if (!filter_) throw std::invalid_argument("GnssInsFilter: null filter");
  const ProcessNoise& q = config.noise;
  const double g = q.gyro_psd, f = q.accel_psd;
  if (dim_ >= 9) {
    qc_.head<9>() << g, g, g, f, f, f, 0.0, 0.0, 0.0;
    setSensorNoise(q, qc_);
  } else {
    const double fv = f + kGravity * kGravity * g * config.attitude_window;
    qc_ << fv, fv, fv, 0.0, 0.0, 0.0;
  }
}

filters::FilterStatus GnssInsFilter::reset(const Eigen::Vector3d& llh) {
  return reset(llh, InitialUncertainty{config_.initial_attitude_sigma,
                                       Eigen::Vector3d::Constant(config_.initial_velocity_sigma),
                                       config_.initial_position_sigma});
}

filters::FilterStatus GnssInsFilter::reset(const Eigen::Vector3d& llh, const InitialUncertainty& sigma) {
  gate_.restart();
  pending_.active = false;
  const double rm = nav::meridianRadius(llh.x()) + llh.z();
  const double rn = (nav::normalRadius(llh.x()) + llh.z()) * std::cos(llh.x());
  const Eigen::Vector3d& a = sigma.attitude;
  const Eigen::Vector3d& p = sigma.position;  // E N U
  filters::StateVector d(dim_);
  const int o = dim_ >= 9 ? 3 : 0;
  if (dim_ >= 9) d.head<3>() = a.cwiseProduct(a);
  d.segment<3>(o) = sigma.velocity.cwiseProduct(sigma.velocity);
  d(o + 3) = p.y() * p.y() / (rm * rm);
  d(o + 4) = p.x() * p.x() / (rn * rn);
  d(o + 5) = p.z() * p.z();
  setSensorVariances(config_.sensors, d);
  return filter_->reset(filters::StateVector::Zero(dim_), d.asDiagonal());  // eq. (8)
}

void GnssInsFilter::boundAttitude(const filters::StateMatrix& before, filters::StateMatrix& raised) const {
  // raised := D raised D with D = diag(d_i), d_i <= 1 on the attitude states:
  // a congruence, so raised stays positive definite and keeps its correlations.
  filters::StateVector d = filters::StateVector::Ones(dim_);
  for (int i = 0; i < 3; ++i) {
    const double sigma = std::sqrt(raised(i, i));
    const double bound = std::max(config_.max_raised_attitude_sigma, std::sqrt(before(i, i)));
    if (sigma > bound) d(i) = bound / sigma;
  }
  raised = d.asDiagonal() * raised * d.asDiagonal();
}

filters::FilterStatus GnssInsFilter::predict(const nav::NavState& start, const nav::NavState& end,
                                             const nav::ImuMeasurement& sample, double dt) {
  if (!(config_.propagation_interval > 0.0)) return propagate(errorContext(start, sample), errorContext(end, sample), dt);
  if (!pending_.active) {
    pending_.active = true;
    pending_.start = start;
    pending_.f_dt.setZero();
    pending_.w_dt.setZero();
    pending_.dt = 0.0;
  }
  pending_.end = end;
  pending_.f_dt += sample.accel * dt;
  pending_.w_dt += sample.gyro * dt;
  pending_.dt += dt;
  constexpr double kJitter = 1e-9;  // s: an interval of whole IMU steps is full at its last step
  if (pending_.dt >= config_.propagation_interval - kJitter) return completePrediction();
  return {};
}

filters::FilterStatus GnssInsFilter::completePrediction() {
  if (!pending_.active) return {};
  pending_.active = false;
  if (!(pending_.dt > 0.0)) return {};
  // One Heun step (eq. 6) over the interval, about the nominal at its ends,
  // with the interval's mean specific force and rate.
  nav::ImuMeasurement mean;
  mean.accel = pending_.f_dt / pending_.dt;
  mean.gyro = pending_.w_dt / pending_.dt;
  return propagate(errorContext(pending_.start, mean), errorContext(pending_.end, mean), pending_.dt);
}

filters::FilterStatus GnssInsFilter::propagate(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end,
                                               double dt) {
  process_.setContext(start, end);
  const filters::StateMatrix Q = discreteProcessNoise(process_.continuousJacobian(), qc_, dt);
  return filter_->predict(process_, Q, dt);
}

GnssDecision GnssInsFilter::update(const nav::NavState& nominal, const nav::GnssMeasurement& fix,
                                   const Eigen::Vector3d& w_ib_b) {
  const filters::FilterStatus propagated = completePrediction();
  if (!propagated.ok()) {
    GnssDecision d = decision(fix, GnssVerdict::kFilterError, "propagation before the update failed: %.70s",
                              propagated.message());
    d.epoch_t = nominal.t;
    return d;
  }
  GnssDecision d = updateAtEpoch(nominal, fixAtEpoch(fix, nominal), w_ib_b);
  d.epoch_t = nominal.t;
  return d;
}

GnssDecision GnssInsFilter::updateAtEpoch(const nav::NavState& nominal, const nav::GnssMeasurement& fix,
                                          const Eigen::Vector3d& w_ib_b) {
  if (!fix.valid || !fix.llh.allFinite() || !fix.pos_std_enu.allFinite() || (fix.pos_std_enu.array() <= 0.0).any())
    return decision(fix, GnssVerdict::kInvalid, "fix invalid, non-finite or without a positive position sigma");
  const bool vel = config_.use_velocity && fix.has_velocity && fix.vel_enu.allFinite() &&
                   fix.vel_std_enu.allFinite() && (fix.vel_std_enu.array() > 0.0).all();
  const int m = vel ? 6 : 3;
  const int o = dim_ >= 9 ? 3 : 0;
  // eq. (26): Z' rows [V_E V_N V_U] (optional), P_N, P_E, h; H' = diag(1,1,1,R_M+h,(R_N+h)cos L,1).
  const Matrix6d h6 = nav::measurementMatrixGlobal(nominal.llh.x(), nominal.llh.z());
  const bool lever = !config_.lever_arm.isZero();
  nav::NavState antenna = nominal;  // the nominal solution carried to the antenna
  Eigen::Vector3d r_pos = Eigen::Vector3d::Zero(), r_vel = Eigen::Vector3d::Zero();
  Eigen::Matrix3d c_bn = Eigen::Matrix3d::Identity();
  if (lever) {
    c_bn = nominal.q_nb.toRotationMatrix();
    r_pos = c_bn * config_.lever_arm;
    r_vel = c_bn * w_ib_b.cross(config_.lever_arm);
    antenna.llh += nav::enuToLlhDelta(nominal.llh, r_pos);
    antenna.vel_enu += r_vel;
  }
  nav::NavState gps = antenna;
  gps.llh = fix.llh;
  gps.vel_enu = vel ? fix.vel_enu : antenna.vel_enu;
  const Vector6d e = h6 * translational(errorState(antenna, gps));
  filters::MeasJacobian H = filters::MeasJacobian::Zero(m, dim_);
  filters::MeasVector z(m);
  filters::MeasVector r(m);
  const int first = vel ? 0 : 3;
  for (int k = 0; k < m; ++k) {
    H(k, o + first + k) = h6(first + k, first + k);
    z(k) = e(first + k);
  }
  if (lever && dim_ >= 9) {
    // Rows of eq. (26) in E N U order of the lever-arm terms: velocity rows
    // E N U, position rows N E U.
    constexpr int kEnuOfRow[6] = {0, 1, 2, 1, 0, 2};
    const Eigen::Matrix3d att_pos = nav::skew(r_pos), att_vel = nav::skew(r_vel);
    const Eigen::Matrix3d gyro_vel = -c_bn * nav::skew(config_.lever_arm);
    for (int k = 0; k < m; ++k) {
      const int row = first + k, axis = kEnuOfRow[row];
      const bool is_vel = row < 3;
      H.block<1, 3>(k, 0) = is_vel ? att_vel.row(axis) : att_pos.row(axis);
      if (is_vel && dim_ > 9) H.block<1, 3>(k, 9) = gyro_vel.row(axis);
      if (is_vel && dim_ > 15) H.block<1, 3>(k, 15) = gyro_vel.row(axis) * w_ib_b.asDiagonal();
    }
  }
  const Eigen::Vector3d& ps = fix.pos_std_enu;
  if (vel) r.head<3>() = fix.vel_std_enu.cwiseProduct(fix.vel_std_enu);
  r.tail<3>() << ps.y() * ps.y(), ps.x() * ps.x(), ps.z() * ps.z();  // rows N, E, U
  const filters::MeasMatrix R = r.asDiagonal();
  measurement_.setH(H);

  GnssDecision d;
  d.t = fix.t;
  d.dim = m;
  d.threshold = gate_.threshold(m);
  // Chi-square gate on the predicted innovation, before touching the filter.
  const filters::StateMatrix P = filter_->covariance();
  const filters::MeasVector nu = z - H * filter_->state();
  const filters::MeasMatrix S = H * P * H.transpose() + R;
  const Eigen::LLT<filters::MeasMatrix> llt(S);
  d.nis = llt.info() == Eigen::Success ? nu.dot(llt.solve(nu)) : INFINITY;
  const GateAction action = gate_.check(d.nis, m);
  d.gate_armed = gate_.armed();
  if (action == GateAction::kReject) {
    gate_.gated(fix.t, d.nis, m);
    d.verdict = GnssVerdict::kGated;
    std::snprintf(d.reason.data(), d.reason.size(), "NIS %.2f > chi2(%d, %.6g) gate %.2f (%d in a row)", d.nis, m,
                  config_.gate.probability, d.threshold, gate_.consecutiveGated());
    return d;
  }
  if (action == GateAction::kBeforeArmed || action == GateAction::kReopen) {
    filters::StateMatrix P1;
    double scale = 1.0;
    const bool raised = gate_.inflate(P, H, nu, R, P1, scale);
    if (raised && dim_ >= 9) boundAttitude(P, P1);
    const filters::FilterStatus rs = raised ? filter_->reset(filter_->state(), P1) : filters::FilterStatus{};
    if (!raised || !rs.ok()) {
      d.verdict = GnssVerdict::kFilterError;
      std::snprintf(d.reason.data(), d.reason.size(), "raising the covariance to the fix failed: %.60s",
                    raised ? rs.message() : "no finite covariance scale");
      return d;
    }
    d.covariance_scale = scale;
    d.recovered = action == GateAction::kReopen;
    d.before_armed = action == GateAction::kBeforeArmed;
  }
  const int gated_before = gate_.consecutiveGated();
  const filters::FilterStatus st = filter_->update(measurement_, z, R);
  if (!st.ok()) {
    d.verdict = GnssVerdict::kFilterError;
    std::snprintf(d.reason.data(), d.reason.size(), "%.24s: %.80s", filters::toString(st.code()), st.message());
    return d;
  }
  gate_.accepted(action);
  d.verdict = GnssVerdict::kAccepted;
  const char* how = toString(config_.gate.inflation);
  if (d.recovered) {
    std::snprintf(d.reason.data(), d.reason.size(), "accepted after %d gated fixes, covariance raised (NIS %.2f, %s x%.3g)",
                  gated_before, d.nis, how, d.covariance_scale);
  } else if (d.before_armed) {
    std::snprintf(d.reason.data(), d.reason.size(),
                  "NIS %.2f > gate %.2f before the gate is armed (fix %d of %d), covariance raised (%s x%.3g)", d.nis,
                  d.threshold, gate_.acceptedSinceArm(), config_.gate.arm_after, how, d.covariance_scale);
  } else {
    std::snprintf(d.reason.data(), d.reason.size(), "NIS %.2f <= gate %.2f", d.nis, d.threshold);
  }
  return d;
}

filters::FilterStatus GnssInsFilter::updateLinear(const filters::MeasJacobian& H, const filters::MeasVector& z,
                                                  const filters::MeasMatrix& R) {
  if (H.cols() != dim_ || H.rows() != z.size() || R.rows() != z.size() || R.cols() != z.size())
    return filters::FilterStatus::error(filters::StatusCode::DimensionMismatch,
                                        "linear measurement %dx%d, z %d, R %dx%d for %d states",
                                        static_cast<int>(H.rows()), static_cast<int>(H.cols()),
                                        static_cast<int>(z.size()), static_cast<int>(R.rows()),
                                        static_cast<int>(R.cols()), dim_);
  const filters::FilterStatus propagated = completePrediction();
  if (!propagated.ok()) return propagated;
  if (!H.allFinite())
    return filters::FilterStatus::error(filters::StatusCode::NonFiniteInput, "non-finite measurement matrix H");
  measurement_.setH(H);
  return filter_->update(measurement_, z, R);
}

Vector9d GnssInsFilter::error() const {
  const filters::StateVector& x = filter_->state();
  Vector9d out = Vector9d::Zero();
  if (x.size() >= 9) out = x.head<9>();
  if (x.size() == 6) out.tail<6>() = x.head<6>();
  return out;
}

SensorCorrection GnssInsFilter::sensorError() const { return sensorStatesOf(filter_->state()); }

Matrix9d GnssInsFilter::covariance9() const {
  const filters::StateMatrix P = filter_->covariance();
  Matrix9d out = Matrix9d::Zero();
  if (P.rows() >= 9) out = P.topLeftCorner<9, 9>();
  if (P.rows() == 6) out.bottomRightCorner<6, 6>() = P.topLeftCorner<6, 6>();
  return out;
}

filters::FilterStatus GnssInsFilter::clearError() { return filter_->setState(filters::StateVector::Zero(dim_)); }

}  // namespace imanav::fusion
