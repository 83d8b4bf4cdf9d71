// Fusion plugin `single_imu_gps`: the paper's baseline, GPS-aided single IMU
// (fusion::SingleImuEngine: 9-state loosely coupled closed-loop GNSS/INS,
// eqs. 2-3 and 26 with attitude columns) as a node.
#include <optional>
#include <string>

#include "imanav/nodes/conversions.hpp"
#include "imanav/nodes/decision_reporter.hpp"
#include "imanav/nodes/estimator_params.hpp"
#include "imanav/nodes/initial_state_params.hpp"
#include "imanav/nodes/param_files.hpp"
#include "imanav/nodes/solution_guard.hpp"
#include "imanav/runtime/plugin.hpp"
#include "imanav/fusion/single_imu_engine.hpp"

namespace {

namespace nav = imanav::nav;
namespace fusion = imanav::fusion;
namespace fn = imanav::nodes;

class SingleImuGpsNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    log_ = ctx.log;
    init_port_ = ctx.inputPort("init");
    gnss_port_ = ctx.inputPort("gnss");
    nav_port_ = ctx.outputPort("nav");
    const int index = static_cast<int>(p.integer("imu_index"));
    fusion::SingleImuConfig c;
    c.imu_noise = fn::loadNoise(ctx);
    c.noise_scale = p.real("noise_scale");
    if (p.has("bias_window")) c.bias_window = p.real("bias_window");
    fn::applyGnssParams(p, c.filter);
    fn::applyErrorStateParams(p, c.filter);
    fn::applyVehicleConstraintParams(p, c.vehicle);
    c.filter_factory = fn::filterFactory(ctx);
    const auto cal = fn::loadArrayCalibration(ctx, index + 1);
    if (!cal.empty()) c.calibration = cal[static_cast<std::size_t>(index)];
    init_ = fn::initialization(ctx, c.filter);
    c.alignment = init_.alignment;
    aligning_ = init_.alignment.has_value();
    const std::string error_state = fn::describeErrorState(c.filter);
    const std::string constraints = c.vehicle ? fn::describeVehicleConstraints(c.vehicle) : std::string();
    engine_.emplace(std::move(c));
    log_->info("{}", error_state);
    if (!constraints.empty()) log_->info("{}", constraints);
    log_->info("IMU {}, noise variance x {}, filter {}, initial state: {}", index, p.real("noise_scale"),
               p.text("filter"), init_.mode);
  }

  void start() override {
    initialized_ = false;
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
    if (!initialized_ && aligning_) {
      if (in.port == gnss_port_) {
        engine_->addGnss(fn::toMeasurement(in.as<imanav::GnssFix>()));
      } else {
        engine_->addImu(fn::toMeasurement(in.as<imanav::ImuSample>()));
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
      // Declared before `imu`: held by the engine until the IMU epoch of the fix.
      const fusion::GnssDecision d = engine_->addGnss(fn::toMeasurement(in.as<imanav::GnssFix>()));
      if (d.verdict != fusion::GnssVerdict::kPending) fn::logGnssDecision(*log_, d);
      return;
    }
    const nav::StrapdownStatus st = engine_->addImu(fn::toMeasurement(in.as<imanav::ImuSample>()));
    if (st == nav::StrapdownStatus::kPrimed) return;
    if (st != nav::StrapdownStatus::kUpdated) {
      if (bad_++ < 10) log_->warn("IMU sample at {:.3f} s rejected by the mechanization", in.time() * 1e-9);
      return;
    }
    if (const fusion::VehicleConstraints* vc = engine_->vehicleConstraints())
      fn::logConstraintStep(*log_, engine_->lastConstraintStep(), vc->counts().failed_updates);
    const fusion::GnssDecision& d = engine_->lastGnssDecision();
    if (d.epoch_t == in.time()) fn::logGnssDecision(*log_, d);
    imanav::NavSolution sol;
    fn::fillSolution(sol, engine_->solution());
    sol.header.seq = seq_++;
    sol.producer = producer_;
    sol.covariance = engine_->filter().covariance9();
    sol.flags = imanav::kNavHasAttitude | imanav::kNavHasCovariance | fn::gnssFlags(d, in.time());
    sol.imus_used = 1;
    fn::requirePlausible(sol, id_);
    out.emit(nav_port_, imanav::Message(sol));
  }

  void finish() override {
    fn::requireInitialized(initialized_, init_, "single_imu_gps", id_, engine_->aligner());
    if (bad_ > 0) log_->warn("{} IMU samples rejected", bad_);
    log_->info("{} solutions", seq_);
    fn::logGnssCounts(*log_, engine_->filter().gate().stats());
    if (initialized_) log_->info("{}", fn::describeSensorCorrection(engine_->sensorCorrection()));
    if (const fusion::VehicleConstraints* vc = engine_->vehicleConstraints())
      log_->info("{}", fn::describeConstraintCounts(vc->counts()));
  }

 private:
  std::string id_;
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int init_port_ = 0, gnss_port_ = 1, nav_port_ = 0;
  std::optional<fusion::SingleImuEngine> engine_;
  bool initialized_ = false;
  std::uint64_t seq_ = 0, before_init_ = 0, bad_ = 0;
  fn::Initialization init_;
  bool aligning_ = false;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "single_imu_gps";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "GPS-aided single IMU: closed-loop GNSS/INS, 9 states (eqs. 2-3, 26) or 15/21 with sensor biases/scales";
  auto& s = d.params;
  s.integer("imu_index").def(std::int64_t{0}).in(0, 4095).help("which IMU of the calibration file this IMU is");
  fn::declareCommonParams(s);
  fn::declareErrorStateParams(s);
  fn::declareVehicleConstraintParams(s);
  s.real("noise_scale").def(1.0).in(1e-6, 1e6)
      .help("variance factor applied to the noise model for Q (1: the noise file as it is)");
  s.real("bias_window").si("s").atLeast(0).help("error_states navigation: bias window of Q (docs/fusion.md); unset: 10 s");
  fn::declareInitializationParams(s);
  d.ports = {
      imanav::PortSpec::input("init", imanav::MessageType::Nav, "first message sets the initial state (e.g. truth); see initialization", false),
      imanav::PortSpec::input("gnss", imanav::MessageType::Gnss, "GNSS fixes"),
      imanav::PortSpec::input("imu", imanav::MessageType::Imu, "raw samples of the IMU"),
      imanav::PortSpec::output("nav", imanav::MessageType::Nav, "solution at every IMU epoch"),
  };
  d.create_node = [] { return std::make_unique<SingleImuGpsNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
