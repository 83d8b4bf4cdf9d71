#pragma once
// Shared by the fusion node plugins (three_layer, single_imu_gps,
// virtual_imu_gps): message <-> nav type conversion, the estimator built
// through the filter plugin system, calibration and noise files, and the
// GNSS filter parameters. Adapters only; the maths is in imanav::fusion.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "array_calibration.hpp"
#include "imanav/fusion/filter_factory.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/nav/imu_config.hpp"
#include "imanav/runtime/plugin.hpp"
#include "param_files.hpp"

namespace imanav::fusion_nodes {

inline nav::ImuMeasurement toMeasurement(const ImuSample& s) {
  nav::ImuMeasurement m;
  m.t = s.header.t;
  m.imu_index = static_cast<int>(s.imu_index);
  m.gyro = s.angular_rate;
  m.accel = s.specific_force;
  return m;
}

inline nav::GnssMeasurement toMeasurement(const GnssFix& f) {
  nav::GnssMeasurement g;
  g.t = f.header.t;
  g.llh = f.llh;
  g.vel_enu = f.vel_enu;
  g.pos_std_enu = f.pos_std_enu;
  g.vel_std_enu = f.vel_std_enu;
  g.valid = f.valid;
  g.has_velocity = f.has_velocity;
  return g;
}

inline nav::NavState toState(const NavSolution& n) {
  nav::NavState s;
  s.t = n.header.t;
  s.q_nb = n.q_nb;
  s.vel_enu = n.vel_enu;
  s.llh = n.llh;
  return s;
}

inline void fillSolution(NavSolution& out, const nav::NavState& x) {
  out.header.t = x.t;
  out.q_nb = x.q_nb;
  out.vel_enu = x.vel_enu;
  out.llh = x.llh;
}

// End-of-run check of every fusion node: without an `init` message the node
// never produced anything, which is a wiring mistake, not an empty result.
inline void requireInitialized(bool initialized, const char* plugin, const std::string& id) {
  if (!initialized) {
    throw std::runtime_error(std::string(plugin) + " '" + id + "' was never initialised: connect its `init` input (e.g. sim.truth -> " +
                             id + ".init)");
  }
}

// NavSolution flags for the GNSS decision of this epoch.
inline std::uint32_t gnssFlags(const fusion::GnssDecision& d, Timestamp t) {
  if (d.t != t) return 0;
  if (d.verdict == fusion::GnssVerdict::kAccepted) return kNavGnssAided;
  if (d.verdict == fusion::GnssVerdict::kGated || d.verdict == fusion::GnssVerdict::kInvalid ||
      d.verdict == fusion::GnssVerdict::kFilterError)
    return kNavGnssRejected;
  return 0;
}

// A FilterFactory whose every call builds the `filter` plugin with
// `filter_params` (validated each time against that plugin's schema).
inline fusion::FilterFactory filterFactory(const NodeContext& ctx) {
  auto c = std::make_shared<const NodeContext>(ctx);
  return [c] {
    return c->createFilter(c->params.text("filter"), c->params.map("filter_params"), c->params.where("filter"));
  };
}

// Calibration of IMUs 0..count-1 from the `calibration` file (array
// extension rule of sim_ima); empty when the parameter is "".
inline std::vector<nav::ImuDeterministicErrors> loadCalibration(const NodeContext& ctx, int count) {
  if (ctx.params.text("calibration").empty()) return {};
  const auto table = sources::loadParamFile(ctx, "calibration", "calibration",
                                            [](const std::string& f) { return nav::loadImuArrayCalibration(f); });
  return sources::arrayErrors(table, count);
}

inline nav::ImuNoiseModel loadNoise(const NodeContext& ctx) {
  return sources::loadParamFile(ctx, "noise", "noise", [](const std::string& f) { return nav::loadImuNoiseModel(f); });
}

inline void declareCommonParams(ParamSchema& s) {
  s.text("filter").def(std::string("ukf")).help("filter plugin of every estimator (ukf, ekf, ckf, srukf, ...)");
  s.map("filter_params").help("parameters of the filter plugin; unset: its defaults");
  s.text("calibration").def(std::string("builtin:calibration/paper-table1.yaml"))
      .help("calibration YAML removed from the raw samples (inverse of eq. 1) before the engine; \"\" = none");
  s.text("noise").def(std::string("builtin:calibration/mems-noise.yaml"))
      .help("stochastic model of one IMU; the filters' Q derive from it (docs/fusion.md)");
  s.flag("gnss_gate").help("chi-square gate on the eq. (26) innovation; unset: the engine preset's value");
  s.real("gnss_gate_probability").in(0.5, 1.0 - 1e-12).help("gate probability (chi-square quantile); unset: preset (0.9999)");
  s.flag("gnss_use_velocity").help("use the GNSS velocity rows of eq. (26); unset: preset (true)");
  s.real("initial_velocity_sigma").si("m/s").atLeast(0).help("P0 of the GNSS filter, velocity; unset: preset (0.1)");
}

inline void applyGnssParams(const ParamSet& p, fusion::GnssInsConfig& g) {
  if (p.has("gnss_gate")) g.gate = p.flag("gnss_gate");
  if (p.has("gnss_gate_probability")) g.gate_probability = p.real("gnss_gate_probability");
  if (p.has("gnss_use_velocity")) g.use_velocity = p.flag("gnss_use_velocity");
  if (p.has("initial_velocity_sigma")) g.initial_velocity_sigma = p.real("initial_velocity_sigma");
}

inline HealthStatus healthMessage(const ProducerName& node, Timestamp t, std::uint64_t seq, HealthLevel level,
                                  int used, int configured, const char* text) {
  HealthStatus h;
  h.header = {t, seq};
  h.node = node;
  h.level = level;
  h.imus_used = static_cast<std::uint32_t>(used);
  h.imus_configured = static_cast<std::uint32_t>(configured);
  h.text = text;
  return h;
}

}  // namespace imanav::fusion_nodes
