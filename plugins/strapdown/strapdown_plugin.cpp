// Fusion plugin `strapdown`: free-inertial navigation of one IMU with the
// nav Strapdown mechanization, optionally calibrating the raw samples with
// the inverse of the eq. (1) model first. In the layered three-layer graph
// without truth it starts from the joint filter's first feedback (flag
// kNavInitialState: the state at the last IMU epoch, which it then primes
// with, as ThreeLayerEngine does) and removes the array's common sensor
// correction (`correction`) from every sample.
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>

#include "imanav/nodes/array_calibration.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/strapdown.hpp"
#include "imanav/runtime/plugin.hpp"
#include "imanav/nodes/param_files.hpp"

namespace {

using imanav::ConfigError;
namespace nav = imanav::nav;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::uint64_t kMaxLoggedBadSamples = 10;

class StrapdownNode final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    producer_ = ctx.id;
    log_ = ctx.log;
    init_port_ = ctx.inputPort("init");
    reset_port_ = ctx.inputPort("reset");
    correction_port_ = ctx.inputPort("correction");
    nav_port_ = ctx.outputPort("nav");
    imu_index_ = static_cast<std::uint32_t>(p.integer("imu_index"));
    if (!p.text("calibration").empty()) {
      const auto table = imanav::nodes::loadParamFile(
          ctx, "calibration", "calibration", [](const std::string& f) { return imanav::io::loadImuArrayCalibration(f); });
      calibrator_.emplace(imanav::nodes::arrayImuErrors(table, static_cast<int>(imu_index_)));
    }
    configureInitialState(ctx);
  }

  void start() override {
    sd_ = nav::Strapdown{};
    if (initial_) sd_.initialize(*initial_);
    held_.reset();
    correction_ = imanav::fusion::SensorCorrection{};
    corrected_ = false;
    seq_ = bad_ = before_init_ = resets_ = 0;
    warned_index_ = false;
  }

  void process(const imanav::Input& in, imanav::Output& out) override {
    if (in.port == init_port_) {
      if (!sd_.initialized()) initialize(in.as<imanav::NavSolution>());
      return;
    }
    if (in.port == reset_port_) {
      reset(in.as<imanav::NavSolution>());
      return;
    }
    if (in.port == correction_port_) {
      const auto& e = in.as<imanav::ErrorStateEstimate>();
      if (e.dim != imanav::nodes::kSensorCorrectionDim) {
        if (!warned_correction_) log_->warn("sensor correction of {} states ignored (expected 12)", e.dim);
        warned_correction_ = true;
        return;
      }
      correction_ = imanav::nodes::toCorrection(e);
      corrected_ = true;
      return;
    }
    const auto& s = in.as<imanav::ImuSample>();
    if (calibrator_ && s.imu_index != imu_index_ && !warned_index_) {
      warned_index_ = true;
      log_->warn("calibrating IMU {} samples with the errors of IMU {} (imu_index)", s.imu_index, imu_index_);
    }
    nav::ImuMeasurement m = imanav::nodes::toMeasurement(s);
    if (calibrator_) m = calibrator_->apply(m);
    if (!sd_.initialized()) {
      if (before_init_++ == 0) log_->info("IMU samples before the initial state are skipped (first at {:.3f} s)", in.time() * 1e-9);
      held_ = m;  // primes the mechanization if a feedback starts it at this epoch
      return;
    }
    if (corrected_) m = correction_.apply(m);
    const nav::StrapdownStatus st = sd_.update(m);
    if (st != nav::StrapdownStatus::kUpdated && st != nav::StrapdownStatus::kPrimed) {
      badSample(m.t, st);
      return;
    }
    const nav::NavState& x = sd_.state();
    imanav::NavSolution n;
    imanav::nodes::fillSolution(n, x);
    n.header.seq = seq_++;
    n.producer = producer_;
    n.flags = imanav::kNavHasAttitude;
    n.imus_used = 1;
    out.emit(nav_port_, imanav::Message(n));
  }

  void finish() override {
    if (!sd_.initialized()) {
      throw std::runtime_error("strapdown '" + id_ + "' was never initialised (" + std::to_string(before_init_) +
                               " IMU samples skipped): connect its `init` input (e.g. sim.truth -> " + id_ +
                               ".init), start it from a joint filter's feedback (`reset`) or set initial_llh_deg");
    }
    if (bad_ > 0) log_->warn("{} bad IMU samples skipped", bad_);
    log_->info("{} solutions, {} resets from `reset`", seq_, resets_);
  }

 private:
  void configureInitialState(const imanav::NodeContext& ctx) {
    const auto& p = ctx.params;
    const bool any = p.has("initial_velocity") || p.has("initial_attitude_deg");
    if (!p.has("initial_llh_deg")) {
      if (any) {
        const std::string given = p.has("initial_velocity") ? "initial_velocity" : "initial_attitude_deg";
        throw ConfigError(p.where(given), "node '" + id_ + "': " + given + " without initial_llh_deg",
                          "an initial state needs at least initial_llh_deg: [lat, lon, h]; or connect `init`");
      }
      return;
    }
    const auto llh = triple(ctx, "initial_llh_deg");
    nav::NavState s;
    s.llh = {llh[0] * kDeg, llh[1] * kDeg, llh[2]};
    if (std::abs(llh[0]) > 90.0) {
      throw ConfigError(p.where("initial_llh_deg"), "node '" + id_ + "': latitude beyond +-90 deg",
                        "initial_llh_deg is [latitude deg, longitude deg, height m]");
    }
    if (p.has("initial_velocity")) {
      const auto v = triple(ctx, "initial_velocity");
      s.vel_enu = {v[0], v[1], v[2]};
    }
    if (p.has("initial_attitude_deg")) {
      const auto a = triple(ctx, "initial_attitude_deg");
      s.q_nb = nav::quatFromEuler({a[0] * kDeg, a[1] * kDeg, a[2] * kDeg});
    }
    initial_ = s;
  }

  static std::vector<double> triple(const imanav::NodeContext& ctx, const std::string& name) {
    const auto& v = ctx.params.reals(name);
    if (v.size() != 3) {
      throw ConfigError(ctx.params.where(name), "node '" + ctx.id + "': " + name + " needs 3 values, got " +
                                                     std::to_string(v.size()),
                        "e.g. " + name + ": [31.29, 121.5, 500]");
    }
    return v;
  }

  void initialize(const imanav::NavSolution& n) {
    sd_.initialize(imanav::nodes::toState(n));
    log_->info("initialised from '{}' at {:.3f} s", n.producer.view(), n.header.t * 1e-9);
  }

  // Closed loop: the mechanization restarts from the fused solution (the
  // three-layer feedback, docs/paper-mapping.md); it keeps its own time.
  void reset(const imanav::NavSolution& n) {
    if (!sd_.initialized()) {
      if (n.flags & imanav::kNavInitialState) startFrom(n);
      return;
    }
    nav::NavState s = sd_.state();
    s.q_nb = n.q_nb;
    s.vel_enu = n.vel_enu;
    s.llh = n.llh;
    sd_.resetState(s);
    ++resets_;
  }

  // The array's initial state, valid at the last epoch not after its stamp:
  // the held sample of that epoch primes the mechanization.
  void startFrom(const imanav::NavSolution& n) {
    nav::NavState x = imanav::nodes::toState(n);
    if (held_ && held_->t <= x.t) x.t = held_->t;
    sd_.initialize(x);
    if (held_ && held_->t == x.t) {
      const nav::StrapdownStatus st = sd_.update(corrected_ ? correction_.apply(*held_) : *held_);
      if (st != nav::StrapdownStatus::kPrimed) badSample(held_->t, st);
    }
    held_.reset();
    log_->info("started from '{}' (initial state) at {:.3f} s", n.producer.view(), x.t * 1e-9);
  }

  void badSample(imanav::Timestamp t, nav::StrapdownStatus st) {
    ++bad_;
    if (bad_ <= kMaxLoggedBadSamples) {
      const char* why = st == nav::StrapdownStatus::kNonFinite ? "non-finite value" : "time not after the last sample";
      log_->warn("skipped IMU sample at {:.9f} s: {}{}", t * 1e-9, why,
                 bad_ == kMaxLoggedBadSamples ? " (further bad samples are only counted)" : "");
    }
  }

  std::string id_;
  imanav::ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int init_port_ = 0, reset_port_ = 3, correction_port_ = 2, nav_port_ = 0;
  std::uint32_t imu_index_ = 0;
  std::optional<nav::ImuCalibrator> calibrator_;
  std::optional<nav::NavState> initial_;
  nav::Strapdown sd_;
  std::optional<nav::ImuMeasurement> held_;  // the last calibrated sample before the initial state
  imanav::fusion::SensorCorrection correction_;
  bool corrected_ = false, warned_correction_ = false;
  std::uint64_t seq_ = 0, bad_ = 0, before_init_ = 0, resets_ = 0;
  bool warned_index_ = false;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "strapdown";
  d.kind = imanav::PluginKind::Fusion;
  d.version = "1.0.0";
  d.summary = "Free-inertial ENU strapdown navigation of one IMU, optionally calibrated (inverse of eq. 1)";
  auto& s = d.params;
  s.text("calibration").def(std::string()).help("calibration YAML whose IMU imu_index is removed from the samples; empty = none");
  s.integer("imu_index").def(std::int64_t{0}).in(0, 4095).help("which IMU of the calibration file (array rule beyond it)");
  s.reals("initial_llh_deg").help("initial [latitude deg, longitude deg, height m] when `init` is not connected");
  s.reals("initial_velocity").si("m/s").help("initial ENU velocity (default 0) with initial_llh_deg");
  s.reals("initial_attitude_deg").help("initial [yaw, pitch, roll] in deg, eq. (4) convention (default 0)");
  // `init` comes first: at equal timestamps the executors deliver it before
  // the IMU sample, so truth at t0 initialises and the sample at t0 primes.
  d.ports = {
      imanav::PortSpec::input("init", imanav::MessageType::Nav, "first message sets the initial state (e.g. truth)", false),
      imanav::PortSpec::input("imu", imanav::MessageType::Imu, "raw samples of one IMU"),
      // At equal timestamps the correction comes first: it applies to the
      // sample a first (initial-state) reset primes with.
      imanav::PortSpec::feedbackInput("correction", imanav::MessageType::ErrorState,
                                      "feedback: the array's common sensor correction (12 states), removed from every "
                                      "later sample"),
      imanav::PortSpec::feedbackInput("reset", imanav::MessageType::Nav,
                                      "feedback: restart the mechanization from this solution (closed loop); one flagged "
                                      "initial_state starts it"),
      imanav::PortSpec::output("nav", imanav::MessageType::Nav, "solution at every IMU epoch after initialisation"),
  };
  d.create_node = [] { return std::make_unique<StrapdownNode>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
