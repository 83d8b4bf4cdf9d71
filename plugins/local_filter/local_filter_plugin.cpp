// Fusion plugin `local_filter`: layer 1 of Wang et al. 2020 (sec. II.B) as
// its own node, one per IMU s other than the reference. It runs
// fusion::LocalLayer: state eq. (2) (IMU s relative to the reference),
// process model eq. (3) about IMU s's solution, measurement eq. (7) with
// H_s = diag(1,1,1,1,1,1,R_M,R_N cos L,1), filter eqs. (8)-(20) through the
// `filter` plugin. Per epoch it needs IMU s's raw sample (for the specific
// force and rate of eq. 3), IMU s's strapdown solution and the reference
// solution; it emits X_s hat with its covariance and NIS. The `reset`
// feedback (closed loop) restarts it from X_s = 0 when the mechanizations
// were re-centred on the fused solution. Without an `init` input, the
// joint filter's first feedback (flag kNavInitialState) starts it at the
// last IMU epoch, which primes it; `correction` removes the array's common
// sensor correction from the samples (as ThreeLayerEngine does).
#include <optional>

#include "imanav/fusion/local_layer.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/decision_reporter.hpp"
#include "imanav/nodes/epoch_joiner.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/nodes/param_files.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::nodes;

class LocalFilterNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    log_ = ctx.log;
    init_port_ = ctx.inputPort("init");
    imu_port_ = ctx.inputPort("imu");
    nav_port_ = ctx.inputPort("nav");
    ref_port_ = ctx.inputPort("reference");
    reset_port_ = ctx.inputPort("reset");
    correction_port_ = ctx.inputPort("correction");
    out_port_ = ctx.outputPort("local");
    imu_ = static_cast<int>(p.integer("imu_index"));
    fusion::LocalLayerConfig c;
    c.imu_noise = fn::loadNoise(ctx);
    c.bias_window = p.real("local_bias_window");
    c.filter = fn::layerOneFilter(p);
    const auto calibration = fn::loadArrayCalibration(ctx, imu_ + 1);
    if (!calibration.empty()) calibrator_.emplace(calibration[static_cast<std::size_t>(imu_)]);
    layer_.emplace(imu_, c, fn::filterFactory(ctx)());
    log_->info("IMU {} against the reference, filter {}", imu_, p.text("filter"));
  }

  void start() override {
    initialized_ = false;
    held_.reset();
    correction_ = fusion::SensorCorrection{};
    corrected_ = false;
    joiner_.clear();
    for (int part : {kImu, kNav, kRef}) joiner_.need(part);
    seq_ = steps_ = failures_ = resets_ = 0;
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == init_port_) {
      if (!initialized_) {
        layer_->initialize(in.as<imanav::NavSolution>().llh);  // eq. (8)
        initialized_ = true;
      }
      return;
    }
    if (in.port == correction_port_) {
      const auto& e = in.as<imanav::ErrorStateEstimate>();
      if (e.dim == fn::kSensorCorrectionDim) {
        correction_ = fn::toCorrection(e);
        corrected_ = true;
      } else if (!warned_correction_) {
        log_->warn("sensor correction of {} states ignored (expected 12)", e.dim);
        warned_correction_ = true;
      }
      return;
    }
    if (in.port == reset_port_) {
      const auto& n = in.as<imanav::NavSolution>();
      if (initialized_) {
        layer_->recentre(fn::toState(n));
        ++resets_;
      } else if (n.flags & imanav::kNavInitialState) {
        startFrom(n);
      }
      return;
    }
    if (!initialized_) {
      if (in.port == imu_port_) held_ = calibrated(in.as<imanav::ImuSample>());
      return;
    }
    joiner_.at(in.time());
    int part = kRef;
    if (in.port == imu_port_) {
      sample_ = calibrated(in.as<imanav::ImuSample>());
      if (corrected_) sample_ = correction_.apply(sample_);
      part = kImu;
    } else if (in.port == nav_port_) {
      nav_ = fn::toState(in.as<imanav::NavSolution>());
      part = kNav;
    } else {
      ref_ = fn::toState(in.as<imanav::NavSolution>());
      ref_switched_ = (in.as<imanav::NavSolution>().flags & imanav::kNavReferenceSwitched) != 0;
    }
    if (joiner_.add(part)) step(out);
  }

  void finish() override {
    fn::requireInitialized(initialized_, "local_filter", id_);
    if (joiner_.incomplete() > 0)
      log_->warn("{} incomplete epochs (sample, solution or reference missing) skipped", joiner_.incomplete());
    if (failures_ > 0) log_->warn("{} filter steps failed (estimate sent as invalid)", failures_);
    log_->info("{} estimates, {} resets", steps_, resets_);
  }

 private:
  static constexpr int kImu = 0, kNav = 1, kRef = 2;

  nav::ImuMeasurement calibrated(const imanav::ImuSample& s) const {
    const nav::ImuMeasurement m = fn::toMeasurement(s);
    return calibrator_ ? calibrator_->apply(m) : m;
  }

  // eq. (8) at the array's initial state, then the held sample of its epoch
  // primes the filter with IMU s and the reference both at that state.
  void startFrom(const imanav::NavSolution& n) {
    layer_->initialize(n.llh);
    initialized_ = true;
    if (!held_ || held_->t > n.header.t) return;
    nav::NavState x = fn::toState(n);
    x.t = held_->t;
    layer_->step(corrected_ ? correction_.apply(*held_) : *held_, x, x, false);
    held_.reset();
  }

  void step(imanav::Output& out) {
    const fusion::LocalStep s = layer_->step(sample_, nav_, ref_, ref_switched_);  // eqs. (9)-(20) with eq. (7)
    if (s.restarted) log_->info("{:.3f} s: restarted against a new reference IMU", nav_.t * 1e-9);
    if (s.primed_only) return;
    imanav::ErrorStateEstimate e;
    e.header = {nav_.t, seq_++};
    e.producer = producer_;
    e.imu_index = static_cast<std::uint32_t>(imu_);
    e.dim = 9;
    e.valid = s.valid;
    e.nis = s.nis;
    e.x.head<9>() = layer_->estimate();
    e.covariance.topLeftCorner<9, 9>() = layer_->covariance().topLeftCorner(9, 9);
    if (!e.valid && failures_++ < 10) log_->warn("{:.3f} s: local filter step failed: {}", nav_.t * 1e-9, s.status.message());
    ++steps_;
    out.emit(out_port_, imanav::Message(e));
  }

  std::string id_;
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int init_port_ = 0, imu_port_ = 1, nav_port_ = 2, ref_port_ = 3, correction_port_ = 4, reset_port_ = 5, out_port_ = 0;
  int imu_ = 1;
  std::optional<nav::ImuCalibrator> calibrator_;
  std::optional<fusion::LocalLayer> layer_;
  fn::EpochJoiner joiner_;
  nav::ImuMeasurement sample_;
  std::optional<nav::ImuMeasurement> held_;  // the last calibrated sample before the initial state
  fusion::SensorCorrection correction_;
  bool corrected_ = false, warned_correction_ = false;
  nav::NavState nav_, ref_;
  bool initialized_ = false, ref_switched_ = false;
  std::uint64_t seq_ = 0, steps_ = 0, failures_ = 0, resets_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "local_filter";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Layer 1: local filter of IMU s against the reference IMU (eqs. 2-3, 7-20)";
  auto& s = d.params;
  s.integer("imu_index").def(std::int64_t{1}).in(0, imanav::fusion::kMaxImus - 1)
      .help("the IMU s of this filter (its calibration entry and the estimate's imu_index)");
  fn::declareEstimatorParams(s);
  fn::declareLayerOneSensorParams(s);
  s.real("local_bias_window").si("s").def(1.0).atLeast(0).help("bias window of the layer-1 Q (docs/fusion.md)");
  // The epoch joins the sample, IMU s's solution and the reference's in any
  // order; the feedback of an epoch comes after all three (epoch_joiner.hpp).
  d.ports = {
      imanav::PortSpec::input("init", imanav::MessageType::Nav,
                              "first message sets P_s(0) (eq. 8) at its position; or a flagged initial-state `reset`", false),
      imanav::PortSpec::input("imu", imanav::MessageType::Imu, "raw samples of IMU s (calibrated here with `calibration`)"),
      imanav::PortSpec::input("nav", imanav::MessageType::Nav, "strapdown solution of IMU s"),
      imanav::PortSpec::input("reference", imanav::MessageType::Nav,
                              "strapdown solution of the reference IMU (flag reference_switched: restart against it)"),
      imanav::PortSpec::feedbackInput("correction", imanav::MessageType::ErrorState,
                                      "feedback: the array's common sensor correction (12 states), removed from later samples"),
      imanav::PortSpec::feedbackInput("reset", imanav::MessageType::Nav,
                                      "feedback: the mechanizations were re-centred on this solution (closed loop); one "
                                      "flagged initial_state starts the filter"),
      imanav::PortSpec::output("local", imanav::MessageType::ErrorState, "X_s hat (9 states, eq. 2) with P_s and NIS"),
  };
  d.create_node = [] { return std::make_unique<LocalFilterNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
