// Fusion plugin `three_layer_engine`: the IMA-GPS three-layer engine of Wang et
// al. 2020 (fusion::ThreeLayerEngine, layers 1-3, eqs. 2-28) as a node. It
// collects one epoch of all IMU channels, feeds it to the engine and emits
// the final solution Y* (eqs. 27-28), the layer-2 output Y_IMA hat (eq. 22)
// and a health message for every IMU exclusion and gated fix.
#include <array>
#include <span>

#include "imanav/fusion/three_layer_engine.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/decision_reporter.hpp"
#include "imanav/nodes/epoch_joiner.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/nodes/initial_state_params.hpp"
#include "imanav/nodes/param_files.hpp"
#include "imanav/nodes/solution_guard.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::nodes;
using imanav::ConfigError;

class ThreeLayerNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    ima_producer_ = ctx.id + ".ima";
    log_ = ctx.log;
    init_port_ = ctx.inputPort("init");
    gnss_port_ = ctx.inputPort("gnss");
    nav_port_ = ctx.outputPort("nav");
    ima_port_ = ctx.outputPort("ima");
    n_ = static_cast<int>(p.integer("imu_count"));
    reporter_.configure(producer_, log_, ctx.outputPort("health"), n_);

    const nav::ImuNoiseModel noise = fn::loadNoise(ctx);
    fusion::ThreeLayerConfig c = p.text("mode") == "faithful" ? fusion::faithfulConfig(noise, n_)
                                                             : fusion::closedLoopConfig(noise, n_);
    c.reference_imu = fn::referenceImu(ctx, n_);
    if (p.has("recentre_period")) c.recentre_period = p.real("recentre_period");
    if (p.has("local_bias_window")) c.local_bias_window = p.real("local_bias_window");
    if (p.has("joint_bias_window")) c.joint_bias_window = p.real("joint_bias_window");
    fn::applyGnssParams(p, c.joint);
    fn::applyErrorStateParams(p, c.joint);
    // The faithful interpretation outputs layer 3's error state at every epoch: its covariance goes with it.
    if (p.text("mode") == "faithful" && !p.has("covariance_interval")) c.joint.propagation_interval = 0.0;
    c.fault = fn::faultConfig(p);
    c.local_filter = fn::filterFactory(ctx);
    c.joint_filter = fn::filterFactory(ctx);
    c.calibration = fn::loadArrayCalibration(ctx, n_);
    init_ = fn::initialization(ctx, c.joint);
    c.alignment = init_.alignment;
    aligning_ = init_.alignment.has_value();
    if (const char* why = c.validate(); why[0] != '\0') {
      throw ConfigError(ctx.location, "node '" + id_ + "': engine configuration rejected: " + why,
                        "check imu_count, reference_imu, mode with error_states and the fault parameters");
    }
    const std::string error_state = fn::describeErrorState(c.joint);
    engine_ = std::make_unique<fusion::ThreeLayerEngine>(std::move(c));
    log_->info("{} IMUs, {} interpretation, filter {}", n_, p.text("mode"), p.text("filter"));
    log_->info("layer 3 {}", error_state);
    log_->info("initial state: {}", init_.mode);
  }

  void start() override {
    initialized_ = false;
    joiner_.clear();
    for (int i = 0; i < n_; ++i) joiner_.need(i);
    seq_ = before_init_ = bad_ = 0;
    last_decision_t_ = -1;
    warned_index_ = false;
    reporter_.reset();
    if (init_.state) {
      engine_->initialize(*init_.state, init_.sigma);
      initialized_ = true;
    }
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == init_port_) {
      if (!initialized_) {
        engine_->initialize(fn::toState(in.as<imanav::NavSolution>()));
        initialized_ = true;
        log_->info("initialised from '{}' at {:.3f} s", in.as<imanav::NavSolution>().producer.view(), in.time() * 1e-9);
      }
      return;
    }
    if (!initialized_ && aligning_) {
      if (in.port == gnss_port_) {
        engine_->addGnss(fn::toMeasurement(in.as<imanav::GnssFix>()));
      } else {
        collect(in.as<imanav::ImuSample>(), out);
      }
      if (engine_->initialized()) {
        initialized_ = true;
        log_->info("{}", engine_->alignment()->summary);
      }
      return;
    }
    if (!initialized_) {
      if (before_init_++ == 0) log_->info("inputs before the initial state are skipped (first at {:.3f} s)", in.time() * 1e-9);
      return;
    }
    if (in.port == gnss_port_) {
      // Declared before `imu`: a fix stamped t arrives before the IMU epoch
      // t and is held by the engine (kPending) until that epoch is added.
      const fusion::GnssDecision d = engine_->addGnss(fn::toMeasurement(in.as<imanav::GnssFix>()));
      if (d.verdict != fusion::GnssVerdict::kPending) reportGnss(d, out);
      return;
    }
    collect(in.as<imanav::ImuSample>(), out);
  }

  void finish() override {
    fn::requireInitialized(initialized_, init_, "three_layer_engine", id_, engine_->aligner());
    if (joiner_.incomplete() > 0) log_->warn("{} incomplete IMU epochs dropped", joiner_.incomplete());
    if (bad_ > 0) log_->warn("{} epochs rejected by the engine", bad_);
    log_->info("{} solutions, GNSS accepted {} rejected {}, reference IMU {}", seq_, engine_->gnssAccepted(),
               engine_->gnssRejected(), engine_->referenceImu());
    fn::logGnssCounts(*log_, engine_->jointLayer().filter().core().gate().stats());
    if (engine_->jointLayer().filter().core().sensorStates() > 0)
      log_->info("{}", fn::describeSensorCorrection(engine_->sensorCorrection()));
  }

 private:
  void collect(const imanav::ImuSample& s, imanav::Output& out) {
    const int i = static_cast<int>(s.imu_index);
    if (i >= n_) {
      if (!warned_index_) log_->warn("samples of IMU {} ignored (imu_count {})", i, n_);
      warned_index_ = true;
      return;
    }
    joiner_.at(s.header.t);
    epoch_t_ = s.header.t;
    epoch_[static_cast<std::size_t>(i)] = fn::toMeasurement(s);
    if (joiner_.add(i)) runEpoch(out);
  }

  void runEpoch(imanav::Output& out) {
    const fusion::EngineStatus st =
        engine_->addImu(std::span<const nav::ImuMeasurement>(epoch_.data(), static_cast<std::size_t>(n_)));
    if (st == fusion::EngineStatus::kPrimed) return;
    if (st == fusion::EngineStatus::kNotInitialized && aligning_ && !initialized_) return;  // went to the alignment
    if (st != fusion::EngineStatus::kOk) {
      if (bad_++ < 10) log_->warn("epoch {:.3f} s: engine status {}", epoch_t_ * 1e-9, fusion::toString(st));
      return;
    }
    reporter_.exclusions(epoch_t_, engine_->layers().included_imus, [&](int i) -> const fusion::ImuHealth& {
      return engine_->health(i);
    }, out);
    const fusion::GnssDecision& d = engine_->lastGnssDecision();
    if (d.epoch_t == epoch_t_ && d.epoch_t != last_decision_t_) reportGnss(d, out);

    const fusion::LayerOutputs& l = engine_->layers();
    const auto used = static_cast<std::uint32_t>(l.included_imus);
    imanav::NavSolution sol;
    fn::fillSolution(sol, engine_->solution());
    sol.header.seq = seq_;
    sol.producer = producer_;
    sol.covariance = engine_->jointLayer().filter().core().covariance9();
    sol.flags = imanav::kNavHasAttitude | imanav::kNavHasCovariance | fn::gnssFlags(d, epoch_t_);
    if (used < static_cast<std::uint32_t>(n_)) sol.flags |= imanav::kNavDegraded;
    sol.imus_used = used;
    sol.imus_mask = fn::imuMask(engine_->compensationLayer().included(), n_);
    fn::requirePlausible(sol, id_);
    out.emit(nav_port_, imanav::Message(sol));

    imanav::NavSolution ima;
    fn::fillSolution(ima, l.ima_fused);
    ima.header.seq = seq_++;
    ima.producer = ima_producer_;
    ima.flags = imanav::kNavHasAttitude | (used < static_cast<std::uint32_t>(n_) ? imanav::kNavDegraded : 0u);
    ima.imus_used = used;
    ima.imus_mask = sol.imus_mask;
    out.emit(ima_port_, imanav::Message(ima));
  }

  void reportGnss(const fusion::GnssDecision& d, imanav::Output& out) {
    last_decision_t_ = d.epoch_t;
    reporter_.gnss(d, d.t, engine_->layers().included_imus, out);
  }

  std::string id_;
  imanav::ProducerName producer_, ima_producer_;
  std::shared_ptr<spdlog::logger> log_;
  int init_port_ = 0, gnss_port_ = 1, nav_port_ = 0, ima_port_ = 1;
  fn::DecisionReporter reporter_;
  int n_ = 5;
  std::unique_ptr<fusion::ThreeLayerEngine> engine_;
  std::array<nav::ImuMeasurement, fusion::kMaxImus> epoch_{};
  fn::EpochJoiner joiner_;
  imanav::Timestamp epoch_t_ = 0, last_decision_t_ = -1;
  bool initialized_ = false, warned_index_ = false;
  std::uint64_t seq_ = 0, before_init_ = 0, bad_ = 0;
  fn::Initialization init_;
  bool aligning_ = false;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "three_layer_engine";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "IMA-GPS three-layer fusion (local filters, IMA compensation, joint filter; eqs. 2-28)";
  auto& s = d.params;
  s.integer("imu_count").def(std::int64_t{5}).in(2, fusion::kMaxImus).help("IMUs in the array (S + 1); each epoch waits for all");
  s.text("mode").def(std::string("closed_loop")).oneOf({"closed_loop", "faithful"})
      .help("closed_loop: working interpretation with feedback; faithful: the paper read as printed, open loop (docs/paper-mapping.md)");
  fn::declareReferenceImuParam(s);
  fn::declareCommonParams(s);
  fn::declareInitializationParams(s);
  fn::declareErrorStateParams(s);
  s.real("recentre_period").si("s").atLeast(0.01).help("closed loop: re-centre the IMUs at least this often; unset: preset (1 s)");
  s.real("local_bias_window").si("s").atLeast(0).help("bias window of the layer-1 Q (docs/fusion.md); unset: preset (1 s)");
  s.real("joint_bias_window").si("s").atLeast(0).help("bias window of the layer-3 Q; unset: preset (10 s)");
  fn::declareFaultParams(s);
  d.ports = {
      imanav::PortSpec::input("init", imanav::MessageType::Nav, "first message sets the initial state of every IMU (e.g. truth); see initialization", false),
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes (eqs. 21, 26)"),
      imanav::PortSpec::inputs("imu", imanav::MessageType::Imu, "raw samples of every IMU (fan-in; imu_index selects the IMU)"),
      imanav::PortSpec::output("nav", imanav::MessageType::Nav, "final solution Y* (eqs. 27-28) at every IMU epoch"),
      imanav::PortSpec::output("ima", imanav::MessageType::Nav, "layer-2 IMA output Y_IMA hat (eq. 22), producer <id>.ima"),
      imanav::PortSpec::output("health", imanav::MessageType::Health, "one message per IMU exclusion or rejected GNSS fix"),
  };
  d.create_node = [] { return std::make_unique<ThreeLayerNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
