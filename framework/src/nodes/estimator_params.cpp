#include "imanav/nodes/estimator_params.hpp"

#include <memory>
#include <string>

#include "imanav/base/config_error.hpp"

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
  s.text("gnss_gate_inflation").oneOf({"scale", "measured_states"})
      .help("how a re-opening (or a fix above the unarmed gate) raises P: scale = whole P x alpha with NIS = m, measured_states = measured variances only; unset: preset (scale)");
}

void declareCommonParams(ParamSchema& s) {
  declareEstimatorParams(s);
  declareGnssParams(s);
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
