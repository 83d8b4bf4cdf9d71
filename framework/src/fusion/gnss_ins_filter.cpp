#include "imanav/fusion/gnss_ins_filter.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <stdexcept>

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

}  // namespace

GnssInsFilter::GnssInsFilter(const GnssInsConfig& config, std::unique_ptr<filters::Filter> filter)
    : config_(config),
      dim_(config.estimate_attitude ? 9 : 6),
      filter_(std::move(filter)),
      process_(dim_),
      measurement_(filters::MeasJacobian::Zero(6, dim_)),
      qc_(dim_),
      gate_(config.gate) {
  if (!filter_) throw std::invalid_argument("GnssInsFilter: null filter");
  const double g = config.noise.gyro_psd, f = config.noise.accel_psd;
  if (dim_ == 9) {
    qc_ << g, g, g, f, f, f, 0.0, 0.0, 0.0;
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
  const double rm = nav::meridianRadius(llh.x()) + llh.z();
  const double rn = (nav::normalRadius(llh.x()) + llh.z()) * std::cos(llh.x());
  const Eigen::Vector3d& a = sigma.attitude;
  const Eigen::Vector3d& p = sigma.position;  // E N U
  filters::StateVector d(dim_);
  const int o = dim_ == 9 ? 3 : 0;
  if (dim_ == 9) d.head<3>() = a.cwiseProduct(a);
  d.segment<3>(o) = sigma.velocity.cwiseProduct(sigma.velocity);
  d(o + 3) = p.y() * p.y() / (rm * rm);
  d(o + 4) = p.x() * p.x() / (rn * rn);
  d(o + 5) = p.z() * p.z();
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

filters::FilterStatus GnssInsFilter::predict(const nav::ErrorModelContext& start, const nav::ErrorModelContext& end,
                                             double dt) {
  process_.setContext(start, end);
  const filters::StateMatrix Q = discreteProcessNoise(process_.continuousJacobian(), qc_, dt);
  return filter_->predict(process_, Q, dt);
}

GnssDecision GnssInsFilter::update(const nav::NavState& nominal, const nav::GnssMeasurement& fix) {
  GnssDecision d = updateAtEpoch(nominal, fixAtEpoch(fix, nominal));
  d.epoch_t = nominal.t;
  return d;
}

GnssDecision GnssInsFilter::updateAtEpoch(const nav::NavState& nominal, const nav::GnssMeasurement& fix) {
  if (!fix.valid || !fix.llh.allFinite() || !fix.pos_std_enu.allFinite() || (fix.pos_std_enu.array() <= 0.0).any())
    return decision(fix, GnssVerdict::kInvalid, "fix invalid, non-finite or without a positive position sigma");
  const bool vel = config_.use_velocity && fix.has_velocity && fix.vel_enu.allFinite() &&
                   fix.vel_std_enu.allFinite() && (fix.vel_std_enu.array() > 0.0).all();
  const int m = vel ? 6 : 3;
  const int o = dim_ == 9 ? 3 : 0;
  // eq. (26): Z' rows [V_E V_N V_U] (optional), P_N, P_E, h; H' = diag(1,1,1,R_M+h,(R_N+h)cos L,1).
  const Matrix6d h6 = nav::measurementMatrixGlobal(nominal.llh.x(), nominal.llh.z());
  nav::NavState gps = nominal;
  gps.llh = fix.llh;
  gps.vel_enu = vel ? fix.vel_enu : nominal.vel_enu;
  const Vector6d e = h6 * translational(errorState(nominal, gps));
  filters::MeasJacobian H = filters::MeasJacobian::Zero(m, dim_);
  filters::MeasVector z(m);
  filters::MeasVector r(m);
  const int first = vel ? 0 : 3;
  for (int k = 0; k < m; ++k) {
    H(k, o + first + k) = h6(first + k, first + k);
    z(k) = e(first + k);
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
    if (raised && dim_ == 9) boundAttitude(P, P1);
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

Vector9d GnssInsFilter::error() const {
  const filters::StateVector& x = filter_->state();
  Vector9d out = Vector9d::Zero();
  if (x.size() == 9) out = x.head<9>();
  if (x.size() == 6) out.tail<6>() = x.head<6>();
  return out;
}

Matrix9d GnssInsFilter::covariance9() const {
  const filters::StateMatrix P = filter_->covariance();
  Matrix9d out = Matrix9d::Zero();
  if (P.rows() == 9) out = P.topLeftCorner<9, 9>();
  if (P.rows() == 6) out.bottomRightCorner<6, 6>() = P.topLeftCorner<6, 6>();
  return out;
}

filters::FilterStatus GnssInsFilter::clearError() { return filter_->setState(filters::StateVector::Zero(dim_)); }

}  // namespace imanav::fusion
