#include "imanav/fusion/three_layer_engine.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace imanav::fusion {
namespace {

const ThreeLayerConfig& checked(const ThreeLayerConfig& c) {
  if (const char* why = c.validate(); *why) throw std::invalid_argument(std::string("ThreeLayerConfig: ") + why);
  return c;
}

std::vector<LocalLayer> localLayers(const ThreeLayerConfig& c) {
  // Every IMU gets a local layer, so that the reference can be switched
  // without allocating when it is isolated.
  std::vector<LocalLayer> v;
  v.reserve(static_cast<std::size_t>(c.imu_count));
  for (int i = 0; i < c.imu_count; ++i) v.emplace_back(i, c.localLayer(), c.local_filter());
  return v;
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
    : config_(checked(config)),
      n_(config_.imu_count),
      strapdown_(static_cast<std::size_t>(n_)),
      local_(localLayers(config_)),
      array_(config_.compensationLayer()),
      joint_(config_.jointLayer(), config_.joint_filter()),
      sample_(static_cast<std::size_t>(n_)),
      sensor_states_(config_.joint.sensors.states != SensorStates::kNone),
      last_raw_(static_cast<std::size_t>(n_)),
      nav_(static_cast<std::size_t>(n_)) {
  for (const nav::ImuDeterministicErrors& e : config_.calibration) calibrators_.emplace_back(e);
  if (config_.alignment) aligner_.emplace(*config_.alignment);
}

void ThreeLayerEngine::initialize(const nav::NavState& initial, const std::optional<InitialUncertainty>& sigma) {
  aligner_.reset();
  align_fix_.reset();
  array_.reset();
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    strapdown_[k].initialize(initial);
    nav_[k] = initial;
    local_[k].initialize(initial.llh);
    array_.setSolution(i, initial);
  }
  array_.fuse();
  joint_.initialize(initial, sigma);
  correction_ = SensorCorrection{};
  out_ = LayerOutputs{};
  out_.t = initial.t;
  out_.ima_fused = out_.ima_compensated = out_.solution = initial;
  out_.included_imus = n_;
  last_gnss_ = GnssDecision{};
  initialized_ = true;
  primed_ = false;
  reference_switched_ = false;
  t_ = initial.t;
}

EngineStatus ThreeLayerEngine::addImu(std::span<const nav::ImuMeasurement> samples) {
  if (!initialized_ && !aligner_) return EngineStatus::kNotInitialized;
  if (static_cast<int>(samples.size()) != n_) return EngineStatus::kBadInput;
  const Timestamp t = samples[0].t;
  for (const nav::ImuMeasurement& m : samples)
    if (m.t != t) return EngineStatus::kBadInput;
  // A fix held for the alignment that falls before this epoch goes first
  // (it may end the alignment: this epoch is then the first full one).
  if (!initialized_ && align_fix_ && align_fix_->t < t) alignOn(*std::exchange(align_fix_, std::nullopt));
  if (!initialized_) {  // aligning on the array's mean calibrated sample
    for (int i = 0; i < n_; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      last_raw_[k] = samples[k];
      sample_[k] = calibrators_.empty() ? samples[k] : calibrators_[k].apply(samples[k]);
    }
    std::array<bool, kMaxImus> all;
    all.fill(true);
    aligner_->addImu(meanSample(sample_.data(), all.data(), n_, 0));
    aligned_epoch_ = t;
    // A fix at this epoch's time comes after its samples.
    if (align_fix_ && align_fix_->t == t) alignOn(*std::exchange(align_fix_, std::nullopt));
    return initialized_ ? EngineStatus::kPrimed : EngineStatus::kNotInitialized;
  }
  if (primed_ && t <= t_) return EngineStatus::kBadInput;
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    sample_[k] = correction_.apply(calibrators_.empty() ? samples[k] : calibrators_[k].apply(samples[k]));
    sample_[k].imu_index = i;
  }
  const double dt = toSeconds(t - t_);
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const nav::StrapdownStatus st = strapdown_[k].update(sample_[k]);
    if (st == nav::StrapdownStatus::kUpdated || st == nav::StrapdownStatus::kPrimed) {
      nav_[k] = strapdown_[k].state();
      continue;
    }
    const bool was_ref = i == array_.reference();
    if (!array_.exclude(i, ExclusionReason::kMechanizationFailure, t,
                        "strapdown update failed (non-finite or bad time)") && was_ref)
      return EngineStatus::kReferenceFailure;
    if (was_ref) switchReference();
  }
  t_ = t;
  runLocalLayer();
  if (!primed_) {  // the first sample only primes the mechanizations and layer 1
    primed_ = true;
    out_.t = t;
    return EngineStatus::kPrimed;
  }
  fuseAndPredict(dt);
  return EngineStatus::kOk;
}

void ThreeLayerEngine::runLocalLayer() {
  const int ref = array_.reference();
  const bool switched = reference_switched_;
  reference_switched_ = false;
  for (int i = 0; i < n_; ++i) array_.setSolution(i, nav_[static_cast<std::size_t>(i)]);
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (i == ref || !array_.health(i).included) continue;  // layer 2 does not read their layer-1 outcome
    const LocalStep s = local_[k].step(sample_[k], nav_[k], nav_[static_cast<std::size_t>(ref)], switched);
    array_.setLocal(i, s.valid, local_[k].estimate(), s.nis);
  }
  if (!primed_) return;
  if (array_.assessLocalUpdates(t_)) switchReference();
  if (array_.checkArray(t_) == array_.reference()) switchReference();
  out_.included_imus = array_.includedCount();
}

void ThreeLayerEngine::switchReference() {
  // Layer 2 re-expresses the relative errors against the new reference at
  // once; layer 1 restarts against it at its next step, as the layered
  // graph's local filters do when the reference_selector hands them the
  // new reference's solution.
  for (int i = 0; i < n_; ++i) array_.setSolution(i, nav_[static_cast<std::size_t>(i)]);
  if (array_.switchReference() >= 0) reference_switched_ = true;
}

void ThreeLayerEngine::fuseAndPredict(double dt) {
  const nav::ImuMeasurement mean = meanSample(sample_.data(), array_.included(), n_, array_.reference());
  // A fix held for this epoch enters eq. (21) before the joint prediction, so
  // that layer 3 predicts and updates about the same Y*_IMA (eq. 23).
  if (array_.fuseEpoch(t_)) out_.raw_offset = array_.compensation().rawOffset();  // eqs. (22), (21)
  const nav::NavState y_star_ima = array_.compensated();                          // eq. (23)
  const JointStep step = joint_.step(y_star_ima, array_.fused(), mean, dt);
  out_.t = t_;
  out_.ima_fused = array_.fused();
  out_.ima_compensated = y_star_ima;
  out_.solution = step.solution;  // eqs. (27)-(28)
  out_.applied_offset = array_.compensation().appliedOffset();
  if (step.fix_used) {
    last_gnss_ = step.decision;
    out_.joint_error = joint_.error();
  }
  if (step.recentre) feedback(step.solution);
}

GnssDecision ThreeLayerEngine::addGnss(const nav::GnssMeasurement& fix) {
  if (!initialized_ && aligner_) {
    // The alignment takes every sample not after the fix: a fix after the
    // last epoch waits for the next one (addImu), an older held one goes first.
    if (align_fix_) alignOn(*std::exchange(align_fix_, std::nullopt));
    GnssDecision d;
    d.t = fix.t;
    d.verdict = GnssVerdict::kNotReady;
    if (!initialized_ && fix.t > aligned_epoch_) {
      align_fix_ = fix;
      std::snprintf(d.reason.data(), d.reason.size(), "held for the initial alignment until the next IMU epoch");
    } else if (!initialized_) {
      alignOn(fix);
      std::snprintf(d.reason.data(), d.reason.size(), "used by the initial alignment");
    } else {
      std::snprintf(d.reason.data(), d.reason.size(), "after the initial alignment ended at an earlier fix");
    }
    last_gnss_ = d;
    return d;
  }
  if (!initialized_ || !primed_) {
    GnssDecision d;
    d.t = fix.t;
    d.verdict = GnssVerdict::kNotReady;
    std::snprintf(d.reason.data(), d.reason.size(), "engine not initialised or not primed");
    last_gnss_ = d;
    return d;
  }
  if (fix.t > t_) {
    array_.holdFix(fix);
    joint_.holdFix(fix);
    GnssDecision d;
    d.t = fix.t;
    d.verdict = GnssVerdict::kPending;
    std::snprintf(d.reason.data(), d.reason.size(), "held until the IMU epoch of the fix");
    return d;
  }
  out_.raw_offset = array_.applyFix(fix);                  // eq. (21)
  const nav::NavState y_star_ima = array_.compensated();   // eq. (23)
  last_gnss_ = joint_.update(y_star_ima, fix);             // eq. (26)
  out_.joint_error = joint_.error();
  out_.ima_compensated = y_star_ima;
  out_.applied_offset = array_.compensation().appliedOffset();
  out_.solution = joint_.output(y_star_ima, out_.ima_fused, t_);  // eqs. (27)-(28)
  if (joint_.recentreDue(t_, true)) feedback(out_.solution);
  return last_gnss_;
}

void ThreeLayerEngine::alignOn(const nav::GnssMeasurement& fix) {
  aligner_->addGnss(fix);
  if (aligner_->done()) startFromAlignment();
}

void ThreeLayerEngine::startFromAlignment() {
  const nav::AlignmentResult result = nav::atImu(aligner_->result(), config_.joint.lever_arm);
  initialize(result.state, InitialUncertainty{result.attitude_sigma, result.velocity_sigma, result.position_sigma});
  correction_.gyro_bias = result.gyro_bias;
  aligned_ = result;
  addImu(std::span<const nav::ImuMeasurement>(last_raw_.data(), last_raw_.size()));  // primes at the initial state's time
}

void ThreeLayerEngine::feedback(const nav::NavState& fused) {
  // Closed loop: every IMU restarts from the fused solution Y* (eqs. 27-28),
  // so the layer-1 relative errors and the joint error are zero again.
  for (int i = 0; i < n_; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    nav::NavState f = fused;
    f.t = strapdown_[k].state().t;
    strapdown_[k].resetState(f);
    nav_[k] = f;
    if (array_.health(i).included) local_[k].recentre(f);
  }
  array_.recentre(fused);
  if (sensor_states_) correction_.absorb(joint_.sensorError());
  joint_.recentred(fused);
  out_.ima_fused = out_.ima_compensated = out_.solution = fused;
}

}  // namespace imanav::fusion
