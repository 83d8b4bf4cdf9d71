// Source plugin `sim_ima`: a simulated IMU array, GNSS receiver and ground
// truth from a motion definition (nav trajectory generator, eq. (1) errors,
// seeded noise, GNSS simulator). Outputs are the raw erroneous measurements;
// calibration is applied downstream (strapdown's `calibration`).
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "imanav/nodes/array_calibration.hpp"
#include "imanav/nodes/conversions.hpp"
#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/gnss_sim.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/nav/imu_noise.hpp"
#include "imanav/nav/motion.hpp"
#include "imanav/nav/trajectory.hpp"
#include "imanav/runtime/plugin.hpp"
#include "imanav/nodes/param_files.hpp"

namespace {

using imanav::ConfigError;
using imanav::Timestamp;
namespace nav = imanav::nav;
namespace src = imanav::nodes;

constexpr std::uint64_t kGnssStream = 0x6E55;

// One IMU of the array: eq. (1) errors and, when enabled, noise.
struct ImuChannel {
  std::optional<nav::ImuErrorApplier> errors;  // unset: apply_errors off
  std::optional<nav::ImuSimulator> noisy;

  nav::ImuMeasurement measure(const nav::ImuMeasurement& truth, double dt) {
    if (noisy) return noisy->apply(truth, dt);
    if (errors) return errors->apply(truth);
    return truth;
  }
};

class SimIma final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    log_ = ctx.log;
    imu_port_ = ctx.outputPort("imu");
    gnss_port_ = ctx.outputPort("gnss");
    truth_port_ = ctx.outputPort("truth");
    truth_imu_port_ = ctx.outputPort("truth_imu");
    count_ = static_cast<int>(p.integer("imu_count"));

    motion_ = src::loadParamFile(ctx, "motion", "motion", [](const std::string& f) { return imanav::io::loadMotionDefinition(f); });
    if (p.has("rate_hz")) motion_.imu_rate = p.real("rate_hz");
    try {
      const nav::TrajectoryGenerator check(motion_);
      period_ = check.period();
    } catch (const std::exception& e) {
      const std::string param = p.has("rate_hz") ? "rate_hz" : "motion";
      throw ConfigError(p.where(param), "node '" + ctx.id + "': infeasible motion: " + e.what(),
                        "every segment must last a whole number of IMU periods at " +
                            std::to_string(motion_.imu_rate) + " Hz");
    }
    end_ = p.has("duration") ? imanav::fromSeconds(p.real("duration")) : INT64_MAX;

    configureGnss(ctx);
    configureImus(ctx);
    configureFault(ctx);
  }

  void start() override {
    truth_.clear();
    nav::TrajectoryGenerator gen(motion_);
    truth_.reserve(gen.sampleCount());
    nav::TruthSample s;
    while (gen.next(s) && s.nav.t <= end_) truth_.push_back(s);
    fixes_.clear();
    if (gnss_enabled_ && truth_.size() >= 2) fixes_ = nav::simulateGnss(truth_, gnss_);
    k_ = 0;
    next_fix_ = 0;
    log_->info("{} IMUs, {} epochs at {} Hz ({:.3f} s), {} GNSS fixes", count_, truth_.size(), motion_.imu_rate,
               truth_.empty() ? 0.0 : imanav::toSeconds(truth_.back().nav.t), fixes_.size());
  }

  int outputChannels(int port) const override { return port == imu_port_ ? count_ : -1; }

  bool live() const override { return false; }  // replay: never waits for data

  std::optional<Timestamp> nextTime() override {
    if (k_ >= truth_.size()) return std::nullopt;
    return truth_[k_].nav.t;
  }

  void emitNext(imanav::Output& out) override {
    const nav::TruthSample& s = truth_[k_];
    const Timestamp t = s.nav.t;
    const std::uint64_t seq = k_;
    const double dt = imanav::toSeconds(period_);
    nav::ImuMeasurement reference;
    reference.t = t;
    reference.gyro = s.w_ib_b;
    reference.accel = s.f_b;
    for (int j = 0; j < count_; ++j) {
      nav::ImuMeasurement raw = imus_[j].measure(reference, dt);
      if (j == fault_imu_ && t >= fault_time_) raw.gyro += fault_gyro_bias_;
      imanav::ImuSample m;
      m.header = {t, seq};
      m.imu_index = static_cast<std::uint32_t>(j);
      m.specific_force = raw.accel;
      m.angular_rate = raw.gyro;
      out.emit(imu_port_, imanav::Message(m), j);
    }
    imanav::NavSolution truth;
    truth.header = {t, seq};
    truth.producer = "truth";
    truth.q_nb = s.nav.q_nb;
    truth.vel_enu = s.nav.vel_enu;
    truth.llh = s.nav.llh;
    truth.flags = imanav::kNavTruth | imanav::kNavHasAttitude;
    out.emit(truth_port_, imanav::Message(truth));
    imanav::ImuSample ideal;
    ideal.header = {t, seq};
    ideal.specific_force = s.f_b;
    ideal.angular_rate = s.w_ib_b;
    out.emit(truth_imu_port_, imanav::Message(ideal));
    if (next_fix_ < fixes_.size() && fixes_[next_fix_].t == t) {
      out.emit(gnss_port_, imanav::Message(src::toMessage(fixes_[next_fix_], next_fix_)));
      ++next_fix_;
    }
    ++k_;
  }

 private:
  void configureGnss(const imanav::NodeContext& ctx) {
    const auto& p = ctx.params;
    const double rate = p.real("gnss_rate_hz");
    gnss_enabled_ = rate > 0.0;
    gnss_.rate = gnss_enabled_ ? rate : 1.0;
    gnss_.seed = src::deriveSeed(static_cast<std::uint64_t>(p.integer("seed")), kGnssStream);
    gnss_.latency = imanav::fromSeconds(p.real("gnss_latency"));
    gnss_.with_velocity = p.flag("gnss_with_velocity");
    gnss_.position_sigma_enu = vector3(ctx, "gnss_position_sigma");
    gnss_.velocity_sigma_enu = vector3(ctx, "gnss_velocity_sigma");
    const auto& outages = p.reals("gnss_outages");
    if (outages.size() % 2 != 0) {
      throw ConfigError(p.where("gnss_outages"), "node '" + ctx.id + "': gnss_outages needs pairs of start, end times",
                        "write e.g. gnss_outages: [100, 130, 300, 320] for outages [100 s, 130 s) and [300 s, 320 s)");
    }
    for (std::size_t i = 0; i < outages.size(); i += 2) {
      if (!(outages[i + 1] > outages[i])) {
        throw ConfigError(p.where("gnss_outages"),
                          "node '" + ctx.id + "': GNSS outage #" + std::to_string(i / 2 + 1) + " ends before it starts",
                          "each pair is [start, end) in seconds with end > start");
      }
      gnss_.outages.push_back({imanav::fromSeconds(outages[i]), imanav::fromSeconds(outages[i + 1])});
    }
    if (!gnss_enabled_) return;
    const Timestamp gnss_period = static_cast<Timestamp>(std::llround(1e9 / rate));
    if (gnss_period % period_ != 0) {
      throw ConfigError(p.where("gnss_rate_hz"),
                        "node '" + ctx.id + "': the GNSS period is not a whole number of IMU periods",
                        "choose gnss_rate_hz so that IMU rate / GNSS rate is an integer (e.g. 1, 2, 5, 10 Hz at 100 Hz)");
    }
  }

  void configureFault(const imanav::NodeContext& ctx) {
    const auto& p = ctx.params;
    fault_imu_ = static_cast<int>(p.integer("fault_imu"));
    if (fault_imu_ >= count_) {
      throw ConfigError(p.where("fault_imu"), "node '" + ctx.id + "': fault_imu beyond imu_count",
                        "fault_imu is an IMU index 0..imu_count-1, or -1 for no fault");
    }
    fault_time_ = imanav::fromSeconds(p.real("fault_time"));
    const auto& b = p.reals("fault_gyro_bias");
    if (b.size() != 3) {
      throw ConfigError(p.where("fault_gyro_bias"), "node '" + ctx.id + "': fault_gyro_bias needs 3 values (x, y, z)",
                        "e.g. fault_gyro_bias: [0.5 deg/s, 0, 0]");
    }
    fault_gyro_bias_ = {b[0], b[1], b[2]};
    if (fault_imu_ >= 0) {
      ctx.log->info("fault injected: gyro bias step of [{}, {}, {}] rad/s on IMU {} from {:.3f} s", b[0], b[1], b[2],
                    fault_imu_, imanav::toSeconds(fault_time_));
    }
  }

  void configureImus(const imanav::NodeContext& ctx) {
    const auto& p = ctx.params;
    const bool errors = p.flag("apply_errors");
    const bool noise = p.flag("apply_noise");
    std::vector<nav::ImuDeterministicErrors> table(count_);
    if (errors) {
      const auto cal = src::loadParamFile(ctx, "calibration", "calibration",
                                          [](const std::string& f) { return imanav::io::loadImuArrayCalibration(f); });
      table = src::arrayErrors(cal, count_);
      if (count_ > static_cast<int>(cal.imus.size())) {
        ctx.log->info("imu_count {} exceeds the {} IMUs of the calibration file: IMUs {}..{} drawn from its spread",
                      count_, cal.imus.size(), cal.imus.size(), count_ - 1);
      }
    }
    nav::ImuNoiseModel model;
    if (noise) {
      model = src::loadParamFile(ctx, "noise", "noise", [](const std::string& f) { return imanav::io::loadImuNoiseModel(f); });
    }
    imus_.clear();
    const auto seed = static_cast<std::uint64_t>(p.integer("seed"));
    for (int j = 0; j < count_; ++j) {
      ImuChannel c;
      if (errors) c.errors.emplace(table[j]);
      if (noise) {
        c.noisy.emplace(errors ? table[j] : nav::ImuDeterministicErrors{}, model,
                        src::deriveSeed(seed, static_cast<std::uint64_t>(j)));
      }
      imus_.push_back(std::move(c));
    }
  }

  static Eigen::Vector3d vector3(const imanav::NodeContext& ctx, const std::string& name) {
    const auto& v = ctx.params.reals(name);
    if (v.size() != 3) {
      throw ConfigError(ctx.params.where(name), "node '" + ctx.id + "': " + name + " needs 3 values (E, N, U)",
                        "e.g. " + name + ": [2.5, 2.5, 5.0]");
    }
    return {v[0], v[1], v[2]};
  }

  std::shared_ptr<spdlog::logger> log_;
  nav::MotionDefinition motion_;
  nav::GnssSimConfig gnss_;
  bool gnss_enabled_ = true;
  std::vector<ImuChannel> imus_;
  std::vector<nav::TruthSample> truth_;
  std::vector<nav::GnssMeasurement> fixes_;
  std::size_t k_ = 0, next_fix_ = 0;
  Timestamp period_ = 0, end_ = 0;
  int count_ = 5, imu_port_ = 0, gnss_port_ = 1, truth_port_ = 2, truth_imu_port_ = 3;
  int fault_imu_ = -1;
  Timestamp fault_time_ = 0;
  Eigen::Vector3d fault_gyro_bias_ = Eigen::Vector3d::Zero();
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "sim_ima";
  d.kind = imanav::PluginKind::Source;
  d.version = "1.0.0";
  d.summary = "Simulated IMU array (eq. 1 errors + noise), GNSS and truth from a motion definition";
  const nav::GnssSimConfig g;
  auto& s = d.params;
  s.text("motion").def(std::string("builtin:motion/paper-flight.yaml")).help("motion definition YAML (flight path)");
  s.integer("imu_count").def(std::int64_t{5}).in(1, 64).help("IMUs in the array; beyond the calibration table see docs/sources.md");
  s.real("rate_hz").si("Hz").in(1, 10000).help("IMU rate; unset: the motion file's imu_rate (100 Hz for the paper flight)");
  s.text("calibration").def(std::string("builtin:calibration/paper-table1.yaml")).help("true deterministic errors of the array (Table 1)");
  s.text("noise").def(std::string("builtin:calibration/mems-noise.yaml")).help("stochastic error model of every IMU");
  s.flag("apply_errors").def(true).help("apply the eq. (1) deterministic errors of the calibration file");
  s.flag("apply_noise").def(true).help("add the noise of the noise file");
  s.integer("seed").def(std::int64_t{1}).in(0, 9.2e18).help("seed of the IMU noise and GNSS noise streams");
  s.real("gnss_rate_hz").si("Hz").def(1.0).in(0, 100).help("GNSS fix rate (the paper gives none); 0 = no GNSS");
  s.reals("gnss_position_sigma").si("m").def(std::vector<double>{g.position_sigma_enu.x(), g.position_sigma_enu.y(), g.position_sigma_enu.z()})
      .atLeast(0).help("GNSS position noise, 1 sigma E N U");
  s.reals("gnss_velocity_sigma").si("m/s").def(std::vector<double>{g.velocity_sigma_enu.x(), g.velocity_sigma_enu.y(), g.velocity_sigma_enu.z()})
      .atLeast(0).help("GNSS velocity noise, 1 sigma E N U");
  s.real("gnss_latency").si("s").def(0.0).in(0, 10).help("a fix stamped t describes the vehicle at t - latency");
  s.flag("gnss_with_velocity").def(true).help("fixes carry a velocity");
  s.reals("gnss_outages").si("s").def(std::vector<double>{}).atLeast(0)
      .help("outages as flat start, end pairs: [100, 130, 300, 320] = no fix in [100, 130) and [300, 320)");
  s.real("duration").si("s").atLeast(0).help("stop after this time; unset: the whole motion definition");
  s.integer("fault_imu").def(std::int64_t{-1}).in(-1, 63)
      .help("fault injection (tests of faulty-IMU isolation): this IMU's gyro gets a bias step; -1: none");
  s.reals("fault_gyro_bias").si("rad/s").def(std::vector<double>{0.0, 0.0, 0.0}).help("the bias step, body x y z");
  s.real("fault_time").si("s").def(0.0).atLeast(0).help("time of the bias step");
  d.ports = {
      imanav::PortSpec::outputs("imu", imanav::MessageType::Imu, "raw samples, channel k = IMU k (imu_index k)"),
      imanav::PortSpec::output("gnss", imanav::MessageType::Gnss, "GNSS fixes on IMU epochs"),
      imanav::PortSpec::output("truth", imanav::MessageType::Nav, "true state at every IMU epoch (producer truth)"),
      imanav::PortSpec::output("truth_imu", imanav::MessageType::Imu, "error-free f_b and w_ib_b at every IMU epoch"),
  };
  d.create_node = [] { return std::make_unique<SimIma>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
