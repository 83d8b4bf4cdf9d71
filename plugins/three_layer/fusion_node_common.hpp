#pragma once
// Shared by the fusion node plugins (three_layer, single_imu_gps,
// virtual_imu_gps): message <-> nav type conversion, the estimator built
// through the filter plugin system, calibration and noise files, and the
// GNSS filter parameters. Adapters only; the maths is in imanav::fusion.
#include <array>
#include <bitset>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "array_calibration.hpp"
#include "imanav/fusion/fault_detector.hpp"
#include "imanav/fusion/filter_factory.hpp"
#include "imanav/fusion/gnss_ins_filter.hpp"
#include "imanav/fusion/three_layer_config.hpp"
#include "imanav/io/nav_yaml.hpp"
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
                                            [](const std::string& f) { return io::loadImuArrayCalibration(f); });
  return sources::arrayErrors(table, count);
}

inline nav::ImuNoiseModel loadNoise(const NodeContext& ctx) {
  return sources::loadParamFile(ctx, "noise", "noise", [](const std::string& f) { return io::loadImuNoiseModel(f); });
}

// filter, filter_params, calibration, noise: every node that runs an estimator.
inline void declareEstimatorParams(ParamSchema& s) {
  s.text("filter").def(std::string("ukf")).help("filter plugin of every estimator (ukf, ekf, ckf, srukf, ...)");
  s.map("filter_params").help("parameters of the filter plugin; unset: its defaults");
  s.text("calibration").def(std::string("builtin:calibration/paper-table1.yaml"))
      .help("calibration YAML removed from the raw samples (inverse of eq. 1) before the engine; \"\" = none");
  s.text("noise").def(std::string("builtin:calibration/mems-noise.yaml"))
      .help("stochastic model of one IMU; the filters' Q derive from it (docs/fusion.md)");
}

// The GNSS/INS filter's options (three_layer, joint_filter and the baselines).
inline void declareGnssParams(ParamSchema& s) {
  s.flag("gnss_gate").help("chi-square gate on the eq. (26) innovation; unset: the engine preset's value");
  s.real("gnss_gate_probability").in(0.5, 1.0 - 1e-12).help("gate probability (chi-square quantile); unset: preset (0.9999)");
  s.flag("gnss_use_velocity").help("use the GNSS velocity rows of eq. (26); unset: preset (true)");
  s.real("initial_velocity_sigma").si("m/s").atLeast(0).help("P0 of the GNSS filter, velocity; unset: preset (0.1)");
  s.integer("gnss_gate_reset_after").in(0, 1000)
      .help("after this many consecutive gated fixes the gate re-opens with a raised covariance (0: never); unset: preset (5)");
}

inline void declareCommonParams(ParamSchema& s) {
  declareEstimatorParams(s);
  declareGnssParams(s);
}

// Faulty-IMU detection (fault_detector.hpp): three_layer and ima_compensation.
inline void declareFaultParams(ParamSchema& s) {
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

inline fusion::FaultConfig faultConfig(const ParamSet& p) {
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

// Bits 0..n-1 of `included`.
inline std::uint64_t imuMask(const bool* included, int n) {
  std::uint64_t m = 0;
  for (int i = 0; i < n; ++i)
    if (included[i]) m |= std::uint64_t{1} << i;
  return m;
}

inline void applyGnssParams(const ParamSet& p, fusion::GnssInsConfig& g) {
  if (p.has("gnss_gate")) g.gate = p.flag("gnss_gate");
  if (p.has("gnss_gate_probability")) g.gate_probability = p.real("gnss_gate_probability");
  if (p.has("gnss_use_velocity")) g.use_velocity = p.flag("gnss_use_velocity");
  if (p.has("initial_velocity_sigma")) g.initial_velocity_sigma = p.real("initial_velocity_sigma");
  if (p.has("gnss_gate_reset_after")) g.gate_reset_after = static_cast<int>(p.integer("gnss_gate_reset_after"));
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

// Observable decisions of a fusion node (three_layer, ima_compensation,
// joint_filter): one health message and one warning per IMU newly excluded
// from the array and per GNSS fix that was not used.
class DecisionReporter {
 public:
  void configure(const ProducerName& producer, std::shared_ptr<spdlog::logger> log, int health_port, int imus) {
    producer_ = producer;
    log_ = std::move(log);
    port_ = health_port;
    imus_ = imus;
  }
  void reset() {
    reported_.reset();
    seq_ = 0;
  }
  // health_of(i) -> const fusion::ImuHealth&, for i in [0, imus).
  template <class HealthOf>
  void exclusions(Timestamp t, int used, HealthOf&& health_of, Output& out) {
    for (int i = 0; i < imus_; ++i) {
      const fusion::ImuHealth& h = health_of(i);
      if (h.included || reported_.test(static_cast<std::size_t>(i))) continue;
      reported_.set(static_cast<std::size_t>(i));
      std::array<char, 160> text{};
      std::snprintf(text.data(), text.size(), "IMU %d excluded (%s): %s", i, fusion::toString(h.reason), h.detail.data());
      emit(t, used, text.data(), out);
    }
  }
  // IMU i is back in the array: a later exclusion is reported again.
  void forget(int i) { reported_.reset(static_cast<std::size_t>(i)); }
  // A fix gated, invalid or refused by the filter, or accepted only by
  // re-opening the gate; other accepted fixes are not reported.
  void gnss(const fusion::GnssDecision& d, Timestamp t, int used, Output& out) {
    if (d.verdict != fusion::GnssVerdict::kGated && d.verdict != fusion::GnssVerdict::kInvalid &&
        d.verdict != fusion::GnssVerdict::kFilterError && !d.recovered)
      return;
    std::array<char, 160> text{};
    std::snprintf(text.data(), text.size(), "GNSS fix %s: %s", fusion::toString(d.verdict), d.reason.data());
    emit(t, used, text.data(), out);
  }

 private:
  void emit(Timestamp t, int used, const char* text, Output& out) {
    log_->warn("{:.3f} s: {}", t * 1e-9, text);
    out.emit(port_, Message(healthMessage(producer_, t, seq_++, HealthLevel::Degraded, used, imus_, text)));
  }

  ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int port_ = 0, imus_ = 0;
  std::bitset<fusion::kMaxImus> reported_;
  std::uint64_t seq_ = 0;
};

}  // namespace imanav::fusion_nodes
