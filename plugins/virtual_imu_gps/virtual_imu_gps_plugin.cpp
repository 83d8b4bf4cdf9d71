// Fusion plugin `virtual_imu_gps`: the sensor-level array baseline
// (fusion::VirtualImuEngine: calibrated samples of all IMUs fused into one
// virtual IMU by weighted least squares, then the single GNSS/INS filter with
// the noise variance of a mean of N IMUs) as a node.
#include <array>
#include <optional>
#include <span>
#include <string>

#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/decision_reporter.hpp"
#include "imanav/nodes/epoch_joiner.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/nodes/initial_state_params.hpp"
#include "imanav/nodes/param_files.hpp"
#include "imanav/nodes/solution_guard.hpp"
#include "imanav/runtime/plugin.hpp"
#include "imanav/fusion/three_layer_config.hpp"
#include "imanav/fusion/virtual_imu_engine.hpp"
#include "imanav/nav/imu_error_model.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::nodes;

class VirtualImuGpsNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    log_ = ctx.log;
    init_port_ = ctx.inputPort("init");
    gnss_port_ = ctx.inputPort("gnss");
    nav_port_ = ctx.outputPort("nav");
    n_ = static_cast<int>(p.integer("imu_count"));
    // The array is calibrated here, per IMU, before the sensor-level fusion
    // (the single engine below then gets calibrated data).
    calibrators_.clear();
    for (const auto& e : fn::loadArrayCalibration(ctx, n_)) calibrators_.emplace_back(e);
    fusion::VirtualImuConfig array;
    array.imu_count = n_;
    fusion::SingleImuConfig single;
    single.imu_noise = fn::loadNoise(ctx);
    if (p.has("bias_window")) single.bias_window = p.real("bias_window");
    fn::applyGnssParams(p, single.filter);
    fn::applyErrorStateParams(p, single.filter);
    fn::applyVehicleConstraintParams(p, single.vehicle);
    single.filter_factory = fn::filterFactory(ctx);
    init_ = fn::initialization(ctx, single.filter);
    single.alignment = init_.alignment;
    aligning_ = init_.alignment.has_value();
    const std::string error_state = fn::describeErrorState(single.filter);
    const std::string constraints = single.vehicle ? fn::describeVehicleConstraints(single.vehicle) : std::string();
    engine_.emplace(std::move(array), std::move(single));
    log_->info("{}", error_state);
    if (!constraints.empty()) log_->info("{}", constraints);
    log_->info("{} IMUs, filter {}, initial state: {}", n_, p.text("filter"), init_.mode);
  }

  void start() override {
    initialized_ = false;
    joiner_.clear();
    for (int i = 0; i < n_; ++i) joiner_.need(i);
    seq_ = before_init_ = bad_ = 0;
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
      }
      return;
    }
    if (!initialized_ && !aligning_) {
      if (before_init_++ == 0) log_->info("inputs before the initial state are skipped (first at {:.3f} s)", in.time() * 1e-9);
      return;
    }
    if (in.port == gnss_port_) {
      // Declared before `imu`: held by the engine until the IMU epoch of the fix.
      const fusion::GnssDecision d = engine_->addGnss(fn::toMeasurement(in.as<imanav::GnssFix>()));
      if (!initialized_) {
        // Aligning on the virtual IMU's samples and the fixes.
        if (engine_->engine().initialized()) {
          initialized_ = true;
          log_->info("{}", engine_->engine().alignment()->summary);
        }
        return;
      }
      if (d.verdict != fusion::GnssVerdict::kPending) fn::logGnssDecision(*log_, d);
      return;
    }
    const auto& s = in.as<imanav::ImuSample>();
    const int i = static_cast<int>(s.imu_index);
    if (i >= n_) return;
    joiner_.at(s.header.t);
    epoch_t_ = s.header.t;
    nav::ImuMeasurement m = fn::toMeasurement(s);
    if (!calibrators_.empty()) m = calibrators_[static_cast<std::size_t>(i)].apply(m);
    epoch_[static_cast<std::size_t>(i)] = m;
    if (!joiner_.add(i)) return;
    const nav::StrapdownStatus st =
        engine_->addImu(std::span<const nav::ImuMeasurement>(epoch_.data(), static_cast<std::size_t>(n_)));
    if (!initialized_) return;  // the sample went to the alignment
    if (st == nav::StrapdownStatus::kPrimed) return;
    if (st != nav::StrapdownStatus::kUpdated) {
      if (bad_++ < 10) log_->warn("epoch {:.3f} s rejected by the mechanization", epoch_t_ * 1e-9);
      return;
    }
    if (const fusion::VehicleConstraints* vc = engine_->engine().vehicleConstraints())
      fn::logConstraintStep(*log_, engine_->engine().lastConstraintStep(), vc->counts().failed_updates);
    const fusion::GnssDecision& d = engine_->engine().lastGnssDecision();
    if (d.epoch_t == epoch_t_) fn::logGnssDecision(*log_, d);
    imanav::NavSolution sol;
    fn::fillSolution(sol, engine_->solution());
    sol.header.seq = seq_++;
    sol.producer = producer_;
    sol.covariance = engine_->engine().filter().covariance9();
    sol.flags = imanav::kNavHasAttitude | imanav::kNavHasCovariance | fn::gnssFlags(d, epoch_t_);
    sol.imus_used = static_cast<std::uint32_t>(n_);
    fn::requirePlausible(sol, id_);
    out.emit(nav_port_, imanav::Message(sol));
  }

  void finish() override {
    fn::requireInitialized(initialized_, init_, "virtual_imu_gps", id_, engine_->engine().aligner());
    if (joiner_.incomplete() > 0) log_->warn("{} incomplete IMU epochs dropped", joiner_.incomplete());
    log_->info("{} solutions", seq_);
    fn::logGnssCounts(*log_, engine_->engine().filter().gate().stats());
    if (initialized_) log_->info("{}", fn::describeSensorCorrection(engine_->engine().sensorCorrection()));
    if (const fusion::VehicleConstraints* vc = engine_->engine().vehicleConstraints())
      log_->info("{}", fn::describeConstraintCounts(vc->counts()));
  }

 private:
  std::string id_;
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int init_port_ = 0, gnss_port_ = 1, nav_port_ = 0;
  int n_ = 5;
  std::vector<nav::ImuCalibrator> calibrators_;
  std::optional<fusion::VirtualImuEngine> engine_;
  std::array<nav::ImuMeasurement, fusion::kMaxImus> epoch_{};
  fn::EpochJoiner joiner_;
  imanav::Timestamp epoch_t_ = 0;
  bool initialized_ = false;
  std::uint64_t seq_ = 0, before_init_ = 0, bad_ = 0;
  fn::Initialization init_;
  bool aligning_ = false;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "virtual_imu_gps";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Array baseline: sensor-level virtual IMU (weighted least squares) + GNSS/INS (9, 15 or 21 states)";
  auto& s = d.params;
  s.integer("imu_count").def(std::int64_t{5}).in(1, fusion::kMaxImus).help("IMUs in the array; each epoch waits for all");
  fn::declareCommonParams(s);
  fn::declareErrorStateParams(s);
  fn::declareVehicleConstraintParams(s);
  s.real("bias_window").si("s").atLeast(0).help("error_states navigation: bias window of Q (docs/fusion.md); unset: 10 s");
  fn::declareInitializationParams(s);
  d.ports = {
      imanav::PortSpec::input("init", imanav::MessageType::Nav, "first message sets the initial state (e.g. truth); see initialization", false),
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes"),
      imanav::PortSpec::inputs("imu", imanav::MessageType::Imu, "raw samples of every IMU (fan-in; imu_index selects the IMU)"),
      imanav::PortSpec::output("nav", imanav::MessageType::Nav, "solution at every IMU epoch"),
  };
  d.create_node = [] { return std::make_unique<VirtualImuGpsNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
