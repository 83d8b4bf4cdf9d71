#include "imanav/fusion/three_layer_engine.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace imanav::fusion {
namespace {

ThreeLayerConfig prepared(ThreeLayerConfig c) {
  if (const char* why = c.validate(); *why) throw std::invalid_argument(std::string("ThreeLayerConfig: ") + why);
  c.local.noise = processNoiseFrom(c.imu_noise, c.local_bias_window, 2.0);  // difference of two IMUs
  c.joint.noise = processNoiseFrom(c.imu_noise, c.joint_bias_window, 1.0 / c.imu_count);  // mean of S+1
  return c;
}

}  // namespace

const char* toString(EngineStatus s) {
  switch (s) {
    case EngineStatus::kOk: return "ok";
    case EngineStatus::kPrimed: return "primed";
    case EngineStatus::kNotInitialized: return "not_initialized";
    case EngineStatus::kBadInput: return "bad_input";
    case EngineStatus::kReferenceFailure: return "reference_failure";
  }
  return "?";
}

ThreeLayerEngine::ThreeLayerEngine(ThreeLayerConfig config)
    : config_(prepared(std::move(config))),
      n_(config_.imu_count),
      ref_(config_.reference_imu),
      strapdown_(static_cast<std::size_t>(n_)),
      local_(static_cast<std::size_t>(n_)),
      sample_(static_cast<std::size_t>(n_)),
      prev_nav_(static_cast<std::size_t>(n_)),
      nav_(static_cast<std::size_t>(n_)),
      xhat_(static_cast<std::size_t>(n_), Vector9d::Zero()),
      metric_(static_cast<std::size_t>(n_), Vector9d::Zero()),
      included_(new bool[static_cast<std::size_t>(n_)]),
      local_ok_(new bool[static_cast<std::size_t>(n_)]),
      local_nis_(static_cast<std::size_t>(n_), 0.0),
      health_(static_cast<std::size_t>(n_)),
      faults_(n_, config_.fault),
      compensation_(n_, ref_, config_.compensation),
      joint_(std::make_unique<JointFilter>(config_.joint, config_.joint_filter())) {
  for (const nav::ImuDeterministicErrors& e : config_.calibration) calibrators_.emplace_back(e);
  for (int i = 0; i < n_; ++i) {
    included_[i] = true;
    // Every IMU gets a local filter, so that the reference can be switched
    // without allocating when it is isolated.
    local_[static_cast<std::size_t>(i)] = std::make_unique<LocalFilter>(i, config_.local, config_.local_filter());
    local_ok_[i] = false;
  }
}

void ThreeLayerEngine::initialize(const nav::NavState& initial) {
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    strapdown_[k].initialize(initial);
    prev_nav_[k] = nav_[k] = initial;
    xhat_[k].setZero();
    metric_[k].setZero();
    health_[k] = ImuHealth{};
    included_[i] = true;
    local_[k]->reset(initial.llh);
  }
  ref_ = config_.reference_imu;
  compensation_.setReference(ref_);
  faults_.clearWindows();
  joint_->reset(initial.llh);
  compensation_.clearOffset();
  compensation_.fuse(nav_.data(), xhat_.data(), included_.get());
  joint_prev_nominal_ = initial;
  out_ = LayerOutputs{};
  out_.t = initial.t;
  out_.ima_fused = out_.ima_compensated = out_.solution = initial;
  out_.included_imus = n_;
  last_gnss_ = GnssDecision{};
  has_pending_ = false;
  initialized_ = true;
  primed_ = false;
  t_ = initial.t;
  last_recentre_ = initial.t;
  gnss_accepted_ = gnss_rejected_ = 0;
}

EngineStatus ThreeLayerEngine::addImu(std::span<const nav::ImuMeasurement> samples) {
  if (!initialized_) return EngineStatus::kNotInitialized;
  if (static_cast<int>(samples.size()) != n_) return EngineStatus::kBadInput;
  const Timestamp t = samples[0].t;
  for (const nav::ImuMeasurement& m : samples)
    if (m.t != t) return EngineStatus::kBadInput;
  if (primed_ && t <= t_) return EngineStatus::kBadInput;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    sample_[k] = calibrators_.empty() ? samples[k] : calibrators_[k].apply(samples[k]);
    sample_[k].imu_index = i;
  }
  const double dt = toSeconds(t - t_);
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    prev_nav_[k] = strapdown_[k].state();
    const nav::StrapdownStatus st = strapdown_[k].update(sample_[k]);
    if (st == nav::StrapdownStatus::kUpdated || st == nav::StrapdownStatus::kPrimed) {
      nav_[k] = strapdown_[k].state();
      continue;
    }
    const bool was_ref = i == ref_;
    if (!faults_.exclude(i, ExclusionReason::kMechanizationFailure, t,
                         "strapdown update failed (non-finite or bad time)", health_) && was_ref)
      return EngineStatus::kReferenceFailure;
    if (was_ref) switchReference();
  }
  t_ = t;
  if (!primed_) {  // the first sample only primes the mechanizations
    primed_ = true;
    out_.t = t;
    return EngineStatus::kPrimed;
  }
  runLocalLayer(dt);
  // A fix held for this epoch enters eq. (21) before the joint prediction, so
  // that layer 3 predicts and updates about the same Y*_IMA (eq. 23).
  const bool fix_due = has_pending_ && pending_.t <= t_;
  has_pending_ = has_pending_ && !fix_due;
  fuseAndPredict(dt, fix_due ? &pending_ : nullptr);
  if (fix_due) {
    jointUpdate(pending_);
  } else if (config_.interpretation == Interpretation::kClosedLoop &&
             toSeconds(t_ - last_recentre_) >= config_.recentre_period - 1e-9) {
    feedback();
  }
  return EngineStatus::kOk;
}

void ThreeLayerEngine::runLocalLayer(double dt) {
  const nav::NavState& ref = nav_[static_cast<std::size_t>(ref_)];
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    local_ok_[i] = false;
    if (i == ref_ || !health_[k].included) continue;
    LocalFilter& lf = *local_[k];
    const filters::FilterStatus ps =
        lf.predict(errorContext(prev_nav_[k], sample_[k]), errorContext(nav_[k], sample_[k]), dt);
    LocalUpdate u;
    if (ps.ok()) u = lf.update(nav_[k], ref);
    local_ok_[i] = ps.ok() && u.status.ok() && std::isfinite(u.nis);
    local_nis_[k] = u.nis;
    if (!local_ok_[i]) continue;
    xhat_[k] = lf.estimate();
    metric_[k] = metricError(xhat_[k], ref.llh);
  }
  if (faults_.assessLocalUpdates(ref_, local_ok_.get(), local_nis_.data(), t_, health_)) switchReference();
  metric_[static_cast<std::size_t>(ref_)].setZero();
  if (faults_.checkArray(metric_.data(), t_, health_) == ref_) switchReference();
  int count = 0;
  for (int i = 0; i < n_; ++i) {
    included_[i] = health_[static_cast<std::size_t>(i)].included;
    count += included_[i] ? 1 : 0;
  }
  out_.included_imus = count;
}

void ThreeLayerEngine::switchReference() {
  // The new reference: the included IMU with the most consistent innovations.
  int best = -1;
  for (int i = 0; i < n_; ++i) {
    const ImuHealth& h = health_[static_cast<std::size_t>(i)];
    if (i == ref_ || !h.included) continue;
    if (best < 0 || h.window_nis_sum < health_[static_cast<std::size_t>(best)].window_nis_sum) best = i;
  }
  if (best < 0) return;
  ref_ = best;
  compensation_.setReference(ref_);
  const nav::NavState& ref = nav_[static_cast<std::size_t>(ref_)];
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    xhat_[k].setZero();
    if (i != ref_ && health_[k].included) {
      // Restart layer 1 against the new reference from the measured difference.
      xhat_[k] = navError(nav_[k], ref);
      local_[k]->reset(ref.llh, xhat_[k]);
    }
    metric_[k] = metricError(xhat_[k], ref.llh);
  }
  faults_.clearWindows();
}

void ThreeLayerEngine::computeFusedSample() {
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), f = Eigen::Vector3d::Zero();
  int count = 0;
  for (int i = 0; i < n_; ++i) {
    if (!included_[i]) continue;
    w += sample_[static_cast<std::size_t>(i)].gyro;
    f += sample_[static_cast<std::size_t>(i)].accel;
    ++count;
  }
  fused_sample_ = sample_[static_cast<std::size_t>(ref_)];
  if (count > 0) {
    fused_sample_.gyro = w / count;
    fused_sample_.accel = f / count;
  }
}

void ThreeLayerEngine::fuseAndPredict(double dt, const nav::GnssMeasurement* fix) {
  computeFusedSample();
  const nav::NavState& y_hat = compensation_.fuse(nav_.data(), xhat_.data(), included_.get());  // eq. (22)
  if (fix) updateOffset(*fix);                                                                  // eq. (21)
  const nav::NavState y_star_ima = compensation_.compensated();                                 // eq. (23)
  joint_->predict(errorContext(joint_prev_nominal_, fused_sample_), errorContext(y_star_ima, fused_sample_), dt);
  joint_prev_nominal_ = y_star_ima;
  out_.t = t_;
  out_.ima_fused = y_hat;
  out_.ima_compensated = y_star_ima;
  out_.solution = joint_->output(y_star_ima, y_hat);  // eqs. (27)-(28)
  out_.solution.t = t_;
  out_.applied_offset = compensation_.appliedOffset();
}

void ThreeLayerEngine::updateOffset(const nav::GnssMeasurement& fix) {
  nav::NavState gps = compensation_.fused();
  gps.llh = fix.llh;
  gps.vel_enu = fix.vel_enu;
  out_.raw_offset = compensation_.updateOffset(nav_.data(), included_.get(), gps);  // eq. (21)
}

GnssDecision ThreeLayerEngine::addGnss(const nav::GnssMeasurement& fix) {
  if (!initialized_ || !primed_) {
    GnssDecision d;
    d.t = fix.t;
    d.verdict = GnssVerdict::kNotReady;
    std::snprintf(d.reason.data(), d.reason.size(), "engine not initialised or not primed");
    last_gnss_ = d;
    return d;
  }
  if (fix.t > t_) {
    pending_ = fix;
    has_pending_ = true;
    GnssDecision d;
    d.t = fix.t;
    d.verdict = GnssVerdict::kPending;
    std::snprintf(d.reason.data(), d.reason.size(), "held until the IMU epoch of the fix");
    return d;
  }
  processGnss(fix);
  return last_gnss_;
}

void ThreeLayerEngine::processGnss(const nav::GnssMeasurement& fix) {
  updateOffset(fix);
  jointUpdate(fix);
}

void ThreeLayerEngine::jointUpdate(const nav::GnssMeasurement& fix) {
  const nav::NavState y_star_ima = compensation_.compensated();  // eq. (23)
  last_gnss_ = joint_->update(y_star_ima, fix);                   // eq. (26)
  if (last_gnss_.verdict == GnssVerdict::kAccepted) {
    ++gnss_accepted_;
  } else {
    ++gnss_rejected_;
  }
  out_.joint_error = joint_->error();
  out_.ima_compensated = y_star_ima;
  out_.applied_offset = compensation_.appliedOffset();
  out_.solution = joint_->output(y_star_ima, out_.ima_fused);  // eqs. (27)-(28)
  out_.solution.t = t_;
  if (config_.interpretation == Interpretation::kClosedLoop) feedback();
}

void ThreeLayerEngine::feedback() {
  // Closed loop: every IMU restarts from the fused solution Y* (eqs. 27-28),
  // so the layer-1 relative errors and the joint error are zero again.
  nav::NavState fused = joint_->output(compensation_.compensated(), compensation_.fused());
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    fused.t = strapdown_[k].state().t;
    strapdown_[k].resetState(fused);
    nav_[k] = fused;
    xhat_[k].setZero();
    metric_[k].setZero();
    if (health_[k].included) local_[k]->reset(fused.llh);
  }
  joint_->clearError();
  compensation_.clearOffset();
  compensation_.fuse(nav_.data(), xhat_.data(), included_.get());
  joint_prev_nominal_ = fused;
  out_.ima_fused = out_.ima_compensated = out_.solution = fused;
  last_recentre_ = t_;
}

}  // namespace imanav::fusion
