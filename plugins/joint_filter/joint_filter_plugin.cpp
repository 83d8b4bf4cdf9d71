// Fusion plugin `joint_filter`: layer 3 of Wang et al. 2020 (sec. II.D) as
// its own node (fusion::JointFilter): an error-state filter about the layer-2
// output Y*_IMA, predicted with the mean calibrated sample of the IMUs in the
// array (eq. 25, or eq. 3 with 9 states), updated with the GNSS fix (eq. 26),
// output Y* by eqs. (27)-(28). In the closed-loop reading it sends Y* on
// `feedback` at every fix (and every recentre_period), which re-centres the
// mechanizations and restarts the local filters (docs/paper-mapping.md).
// Without an `init` input (initialization: config or align) it starts the
// whole array as ThreeLayerEngine does: from the config, or from the
// alignment on the array's mean calibrated sample and the fixes; that
// initial state goes out on `feedback` (flag kNavInitialState) and the
// alignment's gyro bias, then layer 3's sensor states, on `correction`.
#include <array>
#include <bitset>
#include <optional>

#include "imanav/fusion/joint_layer.hpp"
#include "imanav/fusion/three_layer_config.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/decision_reporter.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/nodes/initial_state_params.hpp"
#include "imanav/nodes/param_files.hpp"
#include "imanav/nodes/solution_guard.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::nodes;

class JointFilterNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    log_ = ctx.log;
    init_port_ = ctx.inputPort("init");
    gnss_port_ = ctx.inputPort("gnss");
    imu_port_ = ctx.inputPort("imu");
    ima_port_ = ctx.inputPort("ima");
    compensated_port_ = ctx.inputPort("compensated");
    nav_out_ = ctx.outputPort("nav");
    feedback_out_ = ctx.outputPort("feedback");
    correction_out_ = ctx.outputPort("correction");
    n_ = static_cast<int>(p.integer("imu_count"));
    reporter_.configure(producer_, log_, ctx.outputPort("health"), n_);
    // The presets of the three-layer configuration (three_layer_config.cpp).
    const nav::ImuNoiseModel noise = fn::loadNoise(ctx);
    fusion::ThreeLayerConfig preset =
        p.text("mode") == "closed_loop" ? fusion::closedLoopConfig(noise, n_) : fusion::faithfulConfig(noise, n_);
    if (p.has("joint_bias_window")) preset.joint_bias_window = p.real("joint_bias_window");
    if (p.has("recentre_period")) preset.recentre_period = p.real("recentre_period");
    fn::applyGnssParams(p, preset.joint);
    fn::applyErrorStateParams(p, preset.joint);
    // The faithful interpretation outputs layer 3's error state at every epoch: its covariance goes with it.
    if (p.text("mode") == "faithful" && !p.has("covariance_interval")) preset.joint.propagation_interval = 0.0;
    preset.joint_filter = preset.local_filter = fn::filterFactory(ctx);
    if (const char* why = preset.validate(); why[0] != '\0') {
      throw imanav::ConfigError(ctx.location, "node '" + id_ + "': layer-3 configuration rejected: " + why,
                                "check mode with error_states and covariance_interval");
    }
    sensor_states_ = preset.joint.sensors.states != fusion::SensorStates::kNone;
    init_ = fn::initialization(ctx, preset.joint);
    lever_arm_ = preset.joint.lever_arm;
    calibrators_.clear();
    for (const auto& e : fn::loadArrayCalibration(ctx, n_)) calibrators_.emplace_back(e);
    layer_.emplace(preset.jointLayer(), preset.joint_filter());
    log_->info("{} IMUs, {} ({} states), filter {}", n_, p.text("mode"), layer_->filter().core().dim(), p.text("filter"));
    log_->info("layer 3 {}", fn::describeErrorState(preset.joint));
    log_->info("initial state: {}", init_.mode);
  }

  void start() override {
    initialized_ = false;
    aligner_.reset();
    if (init_.alignment) aligner_.emplace(*init_.alignment);
    correction_ = fusion::SensorCorrection{};
    correction_seq_ = 0;
    seen_.reset();
    has_ima_ = false;
    imu_t_ = prev_imu_t_ = -1;
    seq_ = 0;
    reporter_.reset();
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == init_port_) {
      if (!initialized_) {
        layer_->initialize(fn::toState(in.as<imanav::NavSolution>()));
        initialized_ = true;
      }
      return;
    }
    if (!initialized_) {
      if (init_.mode != "input") startArray(in, out);
      return;
    }
    if (in.port == gnss_port_) {
      // A fix is processed at the first epoch with t >= fix.t, if an epoch
      // came before fix.t (before the priming epoch the array is not ready).
      // It arrives after the samples of its own time.
      const auto& f = in.as<imanav::GnssFix>();
      if ((f.header.t > imu_t_ ? imu_t_ : prev_imu_t_) >= 0) layer_->holdFix(fn::toMeasurement(f));
    } else if (in.port == imu_port_) {
      collect(in.as<imanav::ImuSample>());
    } else if (in.port == ima_port_) {
      y_hat_ = fn::toState(in.as<imanav::NavSolution>());
      mask_ = in.as<imanav::NavSolution>().imus_mask;
      used_ = in.as<imanav::NavSolution>().imus_used;
      has_ima_ = true;
    } else if (in.port == compensated_port_) {
      const auto& c = in.as<imanav::NavSolution>();
      if (!has_ima_ || y_hat_.t != c.header.t || imu_t_ != c.header.t || prev_imu_t_ < 0) {
        if (unmatched_++ < 10) log_->warn("{:.3f} s: Y*_IMA without the epoch's Y_IMA hat or IMU samples, skipped", c.header.t * 1e-9);
        return;
      }
      has_ima_ = false;
      runEpoch(fn::toState(c), out);
    }
  }

  // feedback, health and correction answer `gnss`: once the array runs,
  // they are emitted only at the epoch a held fix is used (or rejected).
  bool owesAnswer(int) const override { return !initialized_ || layer_->pendingFix().held(); }

  void finish() override {
    fn::requireInitialized(initialized_, init_, "joint_filter", id_, aligner_ ? &*aligner_ : nullptr);
    if (unmatched_ > 0) log_->warn("{} epochs skipped (inputs did not match)", unmatched_);
    if (layer_->pendingFix().replaced() > 0)
      log_->warn("{} GNSS fixes replaced by a newer one before their epoch", layer_->pendingFix().replaced());
    log_->info("{} solutions, GNSS accepted {} rejected {}, {} feedbacks", seq_, layer_->accepted(), layer_->rejected(),
               layer_->recentres());
    fn::logGnssCounts(*log_, layer_->filter().core().gate().stats());
    if (sensor_states_) log_->info("{}", fn::describeSensorCorrection(correction_));
  }

 private:
  // Before the initial state (config or align): the first complete IMU
  // epoch starts the array from the config; otherwise the epochs and fixes
  // go to the alignment, whose end starts it.
  void startArray(const imanav::Input& in, imanav::Output& out) {
    if (in.port == gnss_port_) {
      if (!aligner_) return;
      aligner_->addGnss(fn::toMeasurement(in.as<imanav::GnssFix>()));
      if (aligner_->done()) {
        const nav::AlignmentResult r = nav::atImu(aligner_->result(), lever_arm_);
        correction_.gyro_bias = r.gyro_bias;
        log_->info("{}", r.summary);
        startFrom(r.state, fusion::InitialUncertainty{r.attitude_sigma, r.velocity_sigma, r.position_sigma}, in.time(), out);
      }
      return;
    }
    if (in.port != imu_port_) return;
    collect(in.as<imanav::ImuSample>());
    if (static_cast<int>(seen_.count()) < n_) return;
    if (aligner_) {
      std::array<bool, fusion::kMaxImus> all;
      all.fill(true);
      nav::ImuMeasurement m = fusion::meanSample(sample_.data(), all.data(), n_, 0);
      m.t = imu_t_;
      aligner_->addImu(m);
      return;
    }
    nav::NavState x = *init_.state;
    x.t = imu_t_;
    startFrom(x, init_.sigma, in.time(), out);
  }

  // Layer 3 from x (valid at the epoch imu_t_), and the array with it: the
  // correction first, then x flagged as the initial state on `feedback`.
  void startFrom(const nav::NavState& x, const std::optional<fusion::InitialUncertainty>& sigma, imanav::Timestamp now,
                 imanav::Output& out) {
    layer_->initialize(x, sigma);
    initialized_ = true;
    out.emit(correction_out_, imanav::Message(correctionMessage(now)));
    imanav::NavSolution sol;
    fn::fillSolution(sol, x);
    sol.header = {now, 0};
    sol.producer = producer_;
    sol.flags = imanav::kNavHasAttitude | imanav::kNavInitialState;
    out.emit(feedback_out_, imanav::Message(sol));
  }

  imanav::ErrorStateEstimate correctionMessage(imanav::Timestamp t) {
    imanav::ErrorStateEstimate e = fn::toMessage(correction_, t, correction_seq_++);
    e.producer = producer_;
    return e;
  }

  void collect(const imanav::ImuSample& s) {
    const int i = static_cast<int>(s.imu_index);
    if (i < 0 || i >= n_) return;
    if (s.header.t != imu_t_) {  // a new epoch of samples
      seen_.reset();
      prev_imu_t_ = imu_t_;
      imu_t_ = s.header.t;
    }
    nav::ImuMeasurement m = fn::toMeasurement(s);
    if (!calibrators_.empty()) m = calibrators_[static_cast<std::size_t>(i)].apply(m);
    // The alignment sees the calibrated samples; layer 3 those corrected too.
    sample_[static_cast<std::size_t>(i)] = initialized_ ? correction_.apply(m) : m;
    seen_.set(static_cast<std::size_t>(i));
  }

  // Mean calibrated sample of the IMUs in the array (imus_mask of Y_IMA hat).
  nav::ImuMeasurement meanSample() const {
    std::array<bool, fusion::kMaxImus> use{};
    for (int i = 0; i < n_; ++i)
      use[static_cast<std::size_t>(i)] = (mask_ == 0 || (mask_ >> i) & 1u) && seen_.test(static_cast<std::size_t>(i));
    nav::ImuMeasurement m = fusion::meanSample(sample_.data(), use.data(), n_, 0);
    m.t = imu_t_;
    return m;
  }

  void runEpoch(const nav::NavState& y_star_ima, imanav::Output& out) {
    const imanav::Timestamp t = y_star_ima.t;
    const fusion::JointStep step =
        layer_->step(y_star_ima, y_hat_, meanSample(), imanav::toSeconds(imu_t_ - prev_imu_t_));  // eqs. (25)-(28)
    if (step.fix_used) reporter_.gnss(step.decision, t, static_cast<int>(used_), out);
    imanav::NavSolution sol;
    fn::fillSolution(sol, step.solution);
    sol.header.seq = seq_++;
    sol.producer = producer_;
    sol.covariance = layer_->filter().core().covariance9();
    sol.flags = imanav::kNavHasAttitude | imanav::kNavHasCovariance | fn::gnssFlags(step.decision, t);
    if (used_ < static_cast<std::uint32_t>(n_)) sol.flags |= imanav::kNavDegraded;
    sol.imus_used = used_;
    sol.imus_mask = mask_;
    fn::requirePlausible(sol, id_);
    out.emit(nav_out_, imanav::Message(sol));
    if (step.recentre) {
      // Closed loop: every IMU restarts from Y*, the joint error is zero
      // again; with sensor states their estimate joins the correction.
      if (sensor_states_) {
        correction_.absorb(layer_->sensorError());
        out.emit(correction_out_, imanav::Message(correctionMessage(t)));
      }
      layer_->recentred(step.solution);
      out.emit(feedback_out_, imanav::Message(sol));
    }
  }

  std::string id_;
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int init_port_ = 0, imu_port_ = 1, gnss_port_ = 2, ima_port_ = 3, compensated_port_ = 4;
  int nav_out_ = 0, feedback_out_ = 1, correction_out_ = 2;
  fn::DecisionReporter reporter_;
  int n_ = 5;
  std::vector<nav::ImuCalibrator> calibrators_;
  std::optional<fusion::JointLayer> layer_;
  std::array<nav::ImuMeasurement, fusion::kMaxImus> sample_{};
  std::bitset<fusion::kMaxImus> seen_;
  nav::NavState y_hat_;
  std::uint64_t mask_ = 0;
  std::uint32_t used_ = 0;
  imanav::Timestamp imu_t_ = -1, prev_imu_t_ = -1;
  bool initialized_ = false, has_ima_ = false, sensor_states_ = false;
  fn::Initialization init_;
  std::optional<nav::InitialAlignment> aligner_;
  Eigen::Vector3d lever_arm_ = Eigen::Vector3d::Zero();
  fusion::SensorCorrection correction_;  // alignment gyro bias, then layer 3's sensor states
  std::uint64_t correction_seq_ = 0;
  std::uint64_t seq_ = 0, unmatched_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "joint_filter";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Layer 3: GPS-IMA joint filter about Y*_IMA (eqs. 24-28), closed-loop feedback";
  auto& s = d.params;
  s.integer("imu_count").def(std::int64_t{5}).in(2, fusion::kMaxImus).help("IMUs in the array (S + 1)");
  s.text("mode").def(std::string("closed_loop")).oneOf({"closed_loop", "faithful"})
      .help("closed_loop: 9 states and feedback; faithful: 6 states (eq. 24), no gate, open loop (docs/paper-mapping.md)");
  fn::declareCommonParams(s);
  fn::declareInitializationParams(s);
  fn::declareErrorStateParams(s);
  s.real("recentre_period").si("s").atLeast(0.01).help("closed loop: re-centre the IMUs at least this often; unset: preset (1 s)");
  s.real("joint_bias_window").si("s").atLeast(0).help("bias window of the layer-3 Q; unset: preset (10 s)");
  // At equal timestamps: samples, fix, Y_IMA hat, then Y*_IMA (which runs
  // the epoch). The alignment thus sees every sample not after a fix.
  d.ports = {
      imanav::PortSpec::input("init", imanav::MessageType::Nav,
                              "first message sets the initial state (e.g. truth); see initialization", false),
      imanav::PortSpec::inputs("imu", imanav::MessageType::Imu, "raw samples of every IMU (the prediction's mean sample)"),
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes (eq. 26)"),
      imanav::PortSpec::input("ima", imanav::MessageType::Nav, "Y_IMA hat of layer 2 (eq. 22; attitude of eq. 28)"),
      imanav::PortSpec::input("compensated", imanav::MessageType::Nav, "Y*_IMA of layer 2 (eq. 23)"),
      imanav::PortSpec::output("nav", imanav::MessageType::Nav, "final solution Y* (eqs. 27-28) at every epoch"),
      imanav::PortSpec::output("feedback", imanav::MessageType::Nav,
                               "closed loop: Y* when the IMUs are to be re-centred; first the initial state (no init input)")
          .answering("gnss"),
      imanav::PortSpec::output("health", imanav::MessageType::Health, "one message per rejected GNSS fix").answering("gnss"),
      imanav::PortSpec::output("correction", imanav::MessageType::ErrorState,
                               "the array's common sensor correction (12 states): at the start, then at every re-centring "
                               "with sensor states")
          .answering("gnss"),
  };
  d.create_node = [] { return std::make_unique<JointFilterNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
