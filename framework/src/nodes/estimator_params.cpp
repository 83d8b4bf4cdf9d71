#include "imanav/nodes/estimator_params.hpp"

#include <memory>
#include <string>

#include <spdlog/fmt/fmt.h>

#include "imanav/base/config_error.hpp"
#include "imanav/fusion/three_layer_config.hpp"

namespace imanav::nodes {

void declareEstimatorParams(ParamSchema& s) {
  s.text("filter").def(std::string("ukf")).help("filter plugin of every estimator (ukf, ekf, ckf, srukf, ...)");
  s.map("filter_params").help("parameters of the filter plugin; unset: its defaults");
  s.text("calibration").def(std::string())
      .help("calibration YAML removed from the raw samples (inverse of eq. 1) before the engine; \"\" (default): none, "
            "the samples are used as recorded (configs/paper name the paper's Table 1 file)");
  s.text("noise").def(std::string("builtin:calibration/mems-noise.yaml"))
      .help("stochastic model of one IMU; the filters' Q derive from it (docs/fusion.md)");
}

void declareGnssParams(ParamSchema& s) {
  s.flag("gnss_gate").help("chi-square gate on the eq. (26) innovation; unset: the engine preset's value");
  s.real("gnss_gate_probability").in(0.5, 1.0 - 1e-12).help("gate probability (chi-square quantile); unset: preset (0.9999)");
  s.flag("gnss_use_velocity").help("use the GNSS velocity rows of eq. (26); unset: preset (true)");
  s.real("initial_velocity_sigma").si("m/s").atLeast(0).help("P0 of the GNSS filter, velocity; unset: preset (0.1)");
  s.integer("gnss_gate_reset_after").in(0, 1000)
      .help("after this many consecutive gated fixes the gate re-opens with a raised covariance (0: never); unset: preset (5)");
  s.integer("gnss_gate_after_fixes").in(0, 100000)
      .help("accepted fixes before the gate may reject one; before, a fix above it raises the covariance (0: armed at once); unset: preset (20)");
  s.real("gnss_gate_unarmed_limit").atLeast(1)
      .help("before the gate is armed, a fix above it is used only with a NIS of at most this many gates; beyond it is gated (an outlier); unset: preset (1000)");
  s.text("gnss_gate_inflation").oneOf({"scale", "measured_states"})
      .help("how a re-opening (or a fix above the unarmed gate) raises P: scale = whole P x alpha with NIS = m, measured_states = measured variances only; unset: preset (scale)");
}

void declareCommonParams(ParamSchema& s) {
  declareEstimatorParams(s);
  declareGnssParams(s);
}

namespace {

void declareSensorStateChoice(ParamSchema& s, const char* help) {
  const fusion::SensorStateConfig d;
  s.text("error_states").def(std::string("biases")).oneOf({"navigation", "biases", "biases_scales"}).help(help);
  s.real("initial_gyro_bias_sigma").si("rad/s").def(d.initial_gyro_bias_sigma).in(0, 1.0)
      .help("1 sigma of the gyro bias left after calibration and alignment (e.g. \"100 deg/h\")");
  s.real("initial_accel_bias_sigma").si("m/s^2").def(d.initial_accel_bias_sigma).in(0, 10.0)
      .help("1 sigma of the accelerometer bias (e.g. \"10 mg\", \"25000 mGal\")");
}

// error_states and the initial bias sigmas.
fusion::SensorStateConfig sensorStateChoice(const ParamSet& p) {
  fusion::SensorStateConfig c;
  const std::string& e = p.text("error_states");
  c.states = e == "navigation" ? fusion::SensorStates::kNone
             : e == "biases"   ? fusion::SensorStates::kBiases
                               : fusion::SensorStates::kBiasesAndScales;
  c.initial_gyro_bias_sigma = p.real("initial_gyro_bias_sigma");
  c.initial_accel_bias_sigma = p.real("initial_accel_bias_sigma");
  return c;
}

}  // namespace

void declareLayerOneSensorParams(ParamSchema& s) {
  declareSensorStateChoice(s, "layer 3's error state (the joint filter's error_states, with the same bias sigmas): "
                              "with sensor states there, layer 1 estimates the IMU's bias relative to the reference "
                              "(sqrt(2) x these sigmas)");
}

fusion::LocalFilterConfig layerOneFilter(const ParamSet& p) {
  return fusion::withRelativeBiases(fusion::LocalFilterConfig{}, sensorStateChoice(p));
}

void declareErrorStateParams(ParamSchema& s) {
  const fusion::SensorStateConfig d;
  declareSensorStateChoice(s, "error state: navigation = the paper's 9 states (biases folded into Q over bias_window), "
                              "biases = 15 (+ gyro and accelerometer Gauss-Markov biases, tau from the noise model), "
                              "biases_scales = 21 (+ scale factors, KF-GINS' state); configs/paper use navigation");
  s.real("initial_gyro_scale_sigma").si("1").def(d.initial_gyro_scale_sigma).in(0, 0.5)
      .help("biases_scales: 1 sigma of the gyro scale factors (e.g. \"1000 ppm\")");
  s.real("initial_accel_scale_sigma").si("1").def(d.initial_accel_scale_sigma).in(0, 0.5)
      .help("biases_scales: 1 sigma of the accelerometer scale factors");
  s.real("gyro_scale_sigma").si("1").def(d.scale_noise.gyro_sigma).in(0, 0.5)
      .help("biases_scales: Gauss-Markov sigma of the gyro scale factors (tau: the gyro bias's)");
  s.real("accel_scale_sigma").si("1").def(d.scale_noise.accel_sigma).in(0, 0.5)
      .help("biases_scales: Gauss-Markov sigma of the accelerometer scale factors");
  s.reals("lever_arm").si("m").in(-100, 100).help("IMU to GNSS antenna in body_frame [m]; unset: zero");
  s.text("body_frame").def(std::string("rfu")).oneOf({"rfu", "frd"})
      .help("frame of lever_arm: rfu (right, forward, up: the framework's) or frd (forward, right, down: KF-GINS)");
  s.real("covariance_interval").si("s").in(0.0, 1.0)
      .help("the GNSS/INS covariance is propagated once per interval of IMU steps this long (eq. 6 about the "
            "interval's ends with its mean specific force and rate) and before every update; 0: at every IMU step "
            "(configs/paper). The mechanization runs at the IMU rate either way. Unset: 0.05 s (three_layer_engine "
            "faithful: 0)");
}

void applyErrorStateParams(const ParamSet& p, fusion::GnssInsConfig& g) {
  const fusion::SensorStateConfig choice = sensorStateChoice(p);
  g.sensors.states = choice.states;
  g.sensors.initial_gyro_bias_sigma = choice.initial_gyro_bias_sigma;
  g.sensors.initial_accel_bias_sigma = choice.initial_accel_bias_sigma;
  g.sensors.initial_gyro_scale_sigma = p.real("initial_gyro_scale_sigma");
  g.sensors.initial_accel_scale_sigma = p.real("initial_accel_scale_sigma");
  g.sensors.scale_noise.gyro_sigma = p.real("gyro_scale_sigma");
  g.sensors.scale_noise.accel_sigma = p.real("accel_scale_sigma");
  g.propagation_interval = p.has("covariance_interval") ? p.real("covariance_interval") : kDefaultCovarianceInterval;
  if (p.has("lever_arm")) {
    const auto& v = threeValues(p, "lever_arm", "write [x, y, z] in body_frame");
    g.lever_arm = p.text("body_frame") == "frd" ? Eigen::Vector3d(v[1], v[0], -v[2])  // F R D -> R F U
                                                : Eigen::Vector3d(v[0], v[1], v[2]);
  }
}

namespace {

constexpr double kDegPerHour = 180.0 / 3.14159265358979323846 * 3600.0;  // rad/s -> deg/h
constexpr double kMg = 1000.0 / 9.80665;                                // m/s^2 -> mg

std::string triad(const Eigen::Vector3d& v, double to_unit, const char* unit) {
  return fmt::format("[{:.3g}, {:.3g}, {:.3g}] {}", v.x() * to_unit, v.y() * to_unit, v.z() * to_unit, unit);
}

}  // namespace

std::string describeErrorState(const fusion::GnssInsConfig& g) {
  const fusion::SensorStateConfig& s = g.sensors;
  const int n = g.estimate_attitude ? 9 + fusion::sensorStateCount(s.states) : 6;
  std::string out = fmt::format("error state: {} ({} states)", fusion::toString(s.states), n);
  if (s.states != fusion::SensorStates::kNone) {
    out += fmt::format(", initial bias sigma {:.3g} deg/h, {:.3g} mg", s.initial_gyro_bias_sigma * kDegPerHour,
                       s.initial_accel_bias_sigma * kMg);
  }
  if (s.states == fusion::SensorStates::kBiasesAndScales) {
    out += fmt::format(", scale sigma {:.3g} / {:.3g} ppm", s.initial_gyro_scale_sigma * 1e6,
                       s.initial_accel_scale_sigma * 1e6);
  }
  out += g.lever_arm.isZero() ? std::string(", no lever arm") : ", lever arm (R F U) " + triad(g.lever_arm, 1.0, "m");
  if (g.propagation_interval > 0.0)
    out += fmt::format(", covariance propagated every {:.3g} s and before each update", g.propagation_interval);
  return out;
}

std::string describeVehicleConstraints(const std::optional<fusion::VehicleConstraintsConfig>& v) {
  if (!v || !v->any()) return "vehicle constraints: none (zupt and nhc off)";
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  std::string out = "vehicle constraints:";
  if (v->zupt) {
    const fusion::StandstillConfig& s = v->standstill;
    out += fmt::format(" ZUPT sigma {:.3g} m/s every {:.3g} s below {:.3g} m/s, gate {:.6g}, standstill over {:.3g} s "
                       "(std |f| <= {:.3g} m/s^2, |mean |f| - g| <= {:.3g} m/s^2, rms |w| <= {:.3g} deg/s)",
                       v->zupt_velocity_sigma, v->zupt_period, v->zupt_max_speed, v->zupt_gate_probability, s.window,
                       s.accel_std_max, s.accel_mean_tolerance, s.gyro_rms_max * kDeg);
  } else {
    out += " ZUPT off";
  }
  if (v->nhc) {
    out += fmt::format("; NHC sigma {:.3g} m/s every {:.3g} s above {:.3g} m/s and below {:.3g} deg/s, gate {:.6g}, "
                       "mounting [roll, pitch, yaw] [{:.3g}, {:.3g}, {:.3g}] deg, ",
                       v->nhc_sigma, v->nhc_period, v->nhc_min_speed, v->nhc_max_turn_rate * kDeg, v->nhc_gate_probability,
                       v->mounting.roll * kDeg, v->mounting.pitch * kDeg, v->mounting.yaw * kDeg);
    out += v->nhc_lever_arm.isZero() ? std::string("at the IMU")
                                     : "lever arm (R F U) " + triad(v->nhc_lever_arm, 1.0, "m");
  } else {
    out += "; NHC off";
  }
  return out;
}

void logConstraintStep(spdlog::logger& log, const fusion::VehicleConstraintStep& step, std::uint64_t failures,
                       std::uint64_t max_failures) {
  if (step.standstill_started) log.info("standstill detected at {:.3f} s: ZUPT on", toSeconds(step.t));
  if (step.standstill_ended) log.info("moving again at {:.3f} s: ZUPT off", toSeconds(step.t));
  if (step.failed && failures <= max_failures) {
    log.warn("vehicle constraint update at {:.3f} s failed, state kept: {}: {}", toSeconds(step.t),
             filters::toString(step.status.code()), step.status.message());
  }
}

std::string describeConstraintCounts(const fusion::VehicleConstraintCounts& c) {
  return fmt::format(
      "vehicle constraints: {} ZUPT updates in {} standstills ({} gated), {} NHC updates ({} gated), {} failed updates",
      c.zupt_updates, c.standstills, c.zupt_gated, c.nhc_updates, c.nhc_gated, c.failed_updates);
}

std::string describeSensorCorrection(const fusion::SensorCorrection& c) {
  std::string out = "sensor errors removed at the end: gyro bias " + triad(c.gyro_bias, kDegPerHour, "deg/h") +
                    ", accelerometer bias " + triad(c.accel_bias, kMg, "mg");
  if (!c.gyro_scale.isZero() || !c.accel_scale.isZero()) {
    out += ", gyro scale " + triad(c.gyro_scale, 1e6, "ppm") + ", accelerometer scale " + triad(c.accel_scale, 1e6, "ppm");
  }
  return out;
}

void declareVehicleConstraintParams(ParamSchema& s) {
  const fusion::VehicleConstraintsConfig d;
  s.flag("zupt").def(d.zupt)
      .help("zero-velocity update (V = 0, 3 rows) while the IMU detects a standstill (docs/fusion.md, \"Vehicle constraints\")");
  s.real("zupt_velocity_sigma").si("m/s").def(d.zupt_velocity_sigma).in(1e-6, 10)
      .help("zupt: 1 sigma of the zero velocity");
  s.real("zupt_period").si("s").def(d.zupt_period).in(0, 3600).help("zupt: at most one update per period (0: every epoch)");
  s.real("zupt_max_speed").si("m/s").def(d.zupt_max_speed).in(0, 100)
      .help("zupt: no update while the solution's speed is above this (a smooth drive can look static to the IMU)");
  s.real("standstill_window").si("s").def(d.standstill.window).in(1e-3, 60)
      .help("zupt: sliding window of the standstill detector");
  s.real("standstill_accel_std").si("m/s^2").def(d.standstill.accel_std_max).atLeast(0)
      .help("zupt: standstill if the std of |f| over the window is at most this (and the two below)");
  s.real("standstill_accel_tolerance").si("m/s^2").def(d.standstill.accel_mean_tolerance).atLeast(0)
      .help("zupt: |mean |f| - g| at most this (room for the accelerometer bias)");
  s.real("standstill_gyro_rms").si("rad/s").def(d.standstill.gyro_rms_max).atLeast(0)
      .help("zupt: rms of |w| at most this (e.g. \"0.5 deg/s\")");
  s.real("zupt_gate_probability").def(d.zupt_gate_probability).in(0, 1.0 - 1e-12)
      .help("zupt: chi-square gate on the innovation (rejects a standstill detected late while starting to move); 0: none");
  s.integer("standstill_max_samples").def(std::int64_t{d.standstill.max_samples}).in(2, 1 << 20)
      .help("zupt: window capacity in samples (allocated once; must hold standstill_window x IMU rate)");
  s.flag("nhc").def(d.nhc)
      .help("non-holonomic constraint of a car: no lateral and vertical velocity in the vehicle frame (2 rows; 9, 15 or 21 states)");
  s.real("nhc_sigma").si("m/s").def(d.nhc_sigma).in(1e-6, 10).help("nhc: 1 sigma of the lateral and vertical velocity");
  s.real("nhc_period").si("s").def(d.nhc_period).in(0, 3600).help("nhc: one update per period (0: every epoch)");
  s.real("nhc_min_speed").si("m/s").def(d.nhc_min_speed).in(0, 100).help("nhc: only above this speed");
  s.real("nhc_max_turn_rate").si("rad/s").def(d.nhc_max_turn_rate).in(1e-6, 100)
      .help("nhc: only below this angular rate (tyre slip in sharp turns; e.g. \"20 deg/s\")");
  s.real("nhc_gate_probability").def(d.nhc_gate_probability).in(0, 1.0 - 1e-12)
      .help("nhc: chi-square gate on the innovation; 0 (default): none (the innovation grows with the outage's attitude error)");
  s.reals("mounting_rotation").si("rad").in(-2 * 3.14159265358979323846, 2 * 3.14159265358979323846)
      .help("nhc: [roll, pitch, yaw] of the IMU body frame in the vehicle frame (eq. 4 convention, yaw clockwise from the "
            "vehicle's forward axis; same numbers for rfu and frd); unset: zero (IMU axes = vehicle axes)");
  s.reals("nhc_lever_arm").si("m").in(-100, 100)
      .help("nhc: IMU to the constrained point (e.g. the rear axle centre) in body_frame [m]; unset: the IMU");
}

void applyVehicleConstraintParams(const ParamSet& p, std::optional<fusion::VehicleConstraintsConfig>& v) {
  fusion::VehicleConstraintsConfig c;
  c.zupt = p.flag("zupt");
  c.zupt_velocity_sigma = p.real("zupt_velocity_sigma");
  c.zupt_period = p.real("zupt_period");
  c.zupt_max_speed = p.real("zupt_max_speed");
  c.standstill.window = p.real("standstill_window");
  c.standstill.accel_std_max = p.real("standstill_accel_std");
  c.standstill.accel_mean_tolerance = p.real("standstill_accel_tolerance");
  c.standstill.gyro_rms_max = p.real("standstill_gyro_rms");
  c.standstill.max_samples = static_cast<int>(p.integer("standstill_max_samples"));
  c.zupt_gate_probability = p.real("zupt_gate_probability");
  c.nhc = p.flag("nhc");
  c.nhc_sigma = p.real("nhc_sigma");
  c.nhc_period = p.real("nhc_period");
  c.nhc_min_speed = p.real("nhc_min_speed");
  c.nhc_max_turn_rate = p.real("nhc_max_turn_rate");
  c.nhc_gate_probability = p.real("nhc_gate_probability");
  if (p.has("mounting_rotation")) {
    const auto& r = threeValues(p, "mounting_rotation", "write [roll, pitch, yaw]");
    c.mounting.roll = r[0];
    c.mounting.pitch = r[1];
    c.mounting.yaw = r[2];
  }
  if (p.has("nhc_lever_arm")) {
    const auto& l = threeValues(p, "nhc_lever_arm", "write [x, y, z] in body_frame");
    c.nhc_lever_arm = p.text("body_frame") == "frd" ? Eigen::Vector3d(l[1], l[0], -l[2])  // F R D -> R F U
                                                    : Eigen::Vector3d(l[0], l[1], l[2]);
  }
  if (c.any()) {
    v = c;
  } else {
    v.reset();
  }
}

void declareFaultParams(ParamSchema& s) {
  const fusion::FaultConfig f;
  s.flag("fault_detection").def(f.enabled).help("exclude faulty IMUs from eq. (22) (fault_detector.hpp)");
  s.integer("fault_nis_window").def(std::int64_t{f.nis_window}).in(1, 256).help("local-filter updates in the NIS window");
  s.real("fault_gate_probability").def(f.gate_probability).in(0.5, 1.0 - 1e-12).help("chi-square probability of the windowed NIS test");
  s.real("fault_attitude_threshold").si("rad").def(f.attitude_threshold).atLeast(0).help("relative attitude error threshold vs the array median");
  s.real("fault_velocity_threshold").si("m/s").def(f.velocity_threshold).atLeast(0).help("relative velocity error threshold");
  s.real("fault_position_threshold").si("m").def(f.position_threshold).atLeast(0).help("relative position error threshold");
  s.real("fault_spread_factor").def(f.spread_factor).atLeast(0).help("threshold = max(absolute, factor x median deviation)");
  s.integer("fault_min_included").def(std::int64_t{f.min_included}).in(1, fusion::kMaxImus).help("IMUs always kept in the fusion");
}

void declareReferenceImuParam(ParamSchema& s) {
  s.integer("reference_imu").def(std::int64_t{0}).in(0, fusion::kMaxImus - 1)
      .help("reference IMU of layer 1 (sec. II.B) at start; layer 2 may switch it when it is isolated");
}

int referenceImu(const NodeContext& ctx, int imu_count) {
  const int r = static_cast<int>(ctx.params.integer("reference_imu"));
  if (r >= imu_count) {
    throw ConfigError(ctx.params.where("reference_imu"), "node '" + ctx.id + "': reference_imu beyond imu_count",
                      "reference_imu is an IMU index 0..imu_count-1");
  }
  return r;
}

fusion::FaultConfig faultConfig(const ParamSet& p) {
  fusion::FaultConfig c;
  c.enabled = p.flag("fault_detection");
  c.nis_window = static_cast<int>(p.integer("fault_nis_window"));
  c.gate_probability = p.real("fault_gate_probability");
  c.attitude_threshold = p.real("fault_attitude_threshold");
  c.velocity_threshold = p.real("fault_velocity_threshold");
  c.position_threshold = p.real("fault_position_threshold");
  c.spread_factor = p.real("fault_spread_factor");
  c.min_included = static_cast<int>(p.integer("fault_min_included"));
  return c;
}

void applyGnssParams(const ParamSet& p, fusion::GnssInsConfig& g) {
  if (p.has("gnss_gate")) g.gate.enabled = p.flag("gnss_gate");
  if (p.has("gnss_gate_probability")) g.gate.probability = p.real("gnss_gate_probability");
  if (p.has("gnss_use_velocity")) g.use_velocity = p.flag("gnss_use_velocity");
  if (p.has("initial_velocity_sigma")) g.initial_velocity_sigma = p.real("initial_velocity_sigma");
  if (p.has("gnss_gate_reset_after")) g.gate.reopen_after = static_cast<int>(p.integer("gnss_gate_reset_after"));
  if (p.has("gnss_gate_after_fixes")) g.gate.arm_after = static_cast<int>(p.integer("gnss_gate_after_fixes"));
  if (p.has("gnss_gate_unarmed_limit")) g.gate.unarmed_limit = p.real("gnss_gate_unarmed_limit");
  if (p.has("gnss_gate_inflation"))
    g.gate.inflation =
        p.text("gnss_gate_inflation") == "scale" ? fusion::GateInflation::kScale : fusion::GateInflation::kMeasuredStates;
}

fusion::FilterFactory filterFactory(const NodeContext& ctx) {
  auto c = std::make_shared<const NodeContext>(ctx);
  return [c] {
    return c->createFilter(c->params.text("filter"), c->params.map("filter_params"), c->params.where("filter"));
  };
}

}  // namespace imanav::nodes
