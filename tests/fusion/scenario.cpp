#include "scenario.hpp"

#include <chrono>
#include <cmath>
#include <map>

#include "imanav/io/nav_yaml.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/motion.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::io;
using namespace imanav::nav;

namespace fusion_test {

std::string sourcePath(const char* rel) { return std::string(IMANAV_SOURCE_DIR) + "/" + rel; }

const ImuArrayCalibration& table1() {
  static const ImuArrayCalibration c = loadImuArrayCalibration(sourcePath("configs/calibration/paper-table1.yaml"));
  return c;
}

const ImuNoiseModel& memsNoise() {
  static const ImuNoiseModel m = loadImuNoiseModel(sourcePath("configs/calibration/mems-noise.yaml"));
  return m;
}

ImuNoiseModel scaledWhiteNoise(const ImuNoiseModel& m, double variance_scale) {
  ImuNoiseModel out = m;
  out.gyro.white *= std::sqrt(variance_scale);
  out.accel.white *= std::sqrt(variance_scale);
  return out;
}

const std::vector<TruthSample>& truth(double seconds) {
  static std::map<double, std::vector<TruthSample>> cache;
  auto it = cache.find(seconds);
  if (it != cache.end()) return it->second;
  MotionDefinition def = loadMotionDefinition(sourcePath("configs/motion/paper-flight.yaml"));
  std::vector<MotionSegment> kept;
  double total = 0.0;
  for (const MotionSegment& seg : def.segments) {
    if (total >= seconds - 1e-9) break;
    MotionSegment s = seg;
    s.duration = std::min(seg.duration, seconds - total);
    total += s.duration;
    kept.push_back(s);
  }
  def.segments = kept;
  return cache.emplace(seconds, generateTrajectory(def)).first->second;
}

namespace {

ImuMeasurement asMeasurement(const TruthSample& s) {
  ImuMeasurement m;
  m.t = s.nav.t;
  m.gyro = s.w_ib_b;
  m.accel = s.f_b;
  return m;
}

}  // namespace

Scenario makeScenario(const ScenarioOptions& o) {
  Scenario s;
  s.truth = &truth(o.seconds);
  const std::vector<TruthSample>& tr = *s.truth;
  const ImuArrayCalibration& cal = table1();
  // The filters are always tuned for the MEMS model; the data may be noise-free.
  s.array_noise = memsNoise();
  s.single_noise = scaledWhiteNoise(s.array_noise, o.single_white_variance_scale);
  const ImuNoiseModel data_array = o.noise ? s.array_noise : ImuNoiseModel{};
  const ImuNoiseModel data_single = o.noise ? s.single_noise : ImuNoiseModel{};
  std::vector<ImuSimulator> sims;
  std::vector<ImuCalibrator> calibrators;
  for (int i = 0; i < kImus; ++i) {
    sims.emplace_back(cal.imus[i], data_array, o.seed * 1000 + static_cast<std::uint64_t>(i));
    calibrators.emplace_back(cal.imus[i]);
  }
  ImuSimulator single_sim(cal.imus[0], data_single, o.seed * 1000 + 999);
  const double dt = toSeconds(tr[1].nav.t - tr[0].nav.t);
  s.array.resize(tr.size());
  s.single.resize(tr.size());
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const ImuMeasurement m = asMeasurement(tr[k]);
    for (int i = 0; i < kImus; ++i) {
      ImuMeasurement c = calibrators[i].apply(sims[i].apply(m, dt));
      c.imu_index = i;
      if (i == o.fault_imu && toSeconds(m.t) >= o.fault_time) c.gyro += o.fault_gyro_bias;
      s.array[k][i] = c;
    }
    s.single[k] = calibrators[0].apply(single_sim.apply(m, dt));
  }
  GnssSimConfig g = o.gnss;
  g.seed = o.seed * 7919 + 17;
  if (!o.noise) {
    g.position_sigma_enu.setConstant(1e-3);
    g.velocity_sigma_enu.setConstant(1e-4);
  }
  s.gnss = simulateGnss(tr, g);
  if (!o.noise) {  // exact fixes, small nominal sigmas for the filters
    for (GnssMeasurement& f : s.gnss) {
      const TruthSample& t = tr[static_cast<std::size_t>(f.t / (tr[1].nav.t - tr[0].nav.t))];
      f.llh = t.nav.llh;
      f.vel_enu = t.nav.vel_enu;
    }
  }
  return s;
}

Errors evaluate(const Scenario& s, const Step& step) {
  const std::vector<TruthSample>& tr = *s.truth;
  Errors e;
  double v2 = 0.0, p2 = 0.0;
  std::size_t n = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const NavState& sol = step(k);
    if (k == 0) continue;
    const NavState& t = tr[k].nav;
    const double dv = (sol.vel_enu - t.vel_enu).norm();
    const Eigen::Vector3d dp = llhDeltaToEnu(t.llh, sol.llh - t.llh);
    const double hp = dp.head<2>().norm();
    v2 += dv * dv;
    p2 += hp * hp;
    e.max_hpos = std::max(e.max_hpos, hp);
    e.max_att = std::max(e.max_att, attitudeError(sol.q_nb, t.q_nb).norm());
    ++n;
  }
  const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  e.vel_rmse = std::sqrt(v2 / n);
  e.hpos_rmse = std::sqrt(p2 / n);
  e.us_per_epoch = us / static_cast<double>(tr.size());
  return e;
}

Errors gnssErrors(const Scenario& s) {
  const std::vector<TruthSample>& tr = *s.truth;
  const Timestamp period = tr[1].nav.t - tr[0].nav.t;
  Errors e;
  double v2 = 0.0, p2 = 0.0;
  for (const GnssMeasurement& f : s.gnss) {
    const NavState& t = tr[static_cast<std::size_t>(f.t / period)].nav;
    const double dv = (f.vel_enu - t.vel_enu).norm();
    const double hp = llhDeltaToEnu(t.llh, f.llh - t.llh).head<2>().norm();
    v2 += dv * dv;
    p2 += hp * hp;
    e.max_hpos = std::max(e.max_hpos, hp);
  }
  e.vel_rmse = std::sqrt(v2 / s.gnss.size());
  e.hpos_rmse = std::sqrt(p2 / s.gnss.size());
  return e;
}

}  // namespace fusion_test
