#include <algorithm>
#include <cmath>
#include <sstream>

#include "detail.hpp"

namespace imanav::calibration::detail {
namespace {

using Eigen::Vector3d;

using Samples = std::vector<nav::ImuMeasurement>;

std::pair<Samples::const_iterator, Samples::const_iterator> range(const Samples& s, Timestamp t0, Timestamp t1) {
  const auto lo = std::upper_bound(s.begin(), s.end(), t0, [](Timestamp t, const nav::ImuMeasurement& m) { return t < m.t; });
  const auto hi = std::upper_bound(lo, s.end(), t1, [](Timestamp t, const nav::ImuMeasurement& m) { return t < m.t; });
  return {lo, hi};
}

struct Moments {
  Vector3d mean = Vector3d::Zero(), first = Vector3d::Zero(), second = Vector3d::Zero();
  double sigma = 0.0;  // per-sample white-noise sigma, mean over axes
  double peak = 0.0;   // largest |component|
};

template <typename Get>
Moments moments(Samples::const_iterator lo, Samples::const_iterator hi, Get get) {
  Moments m;
  const long n = hi - lo, h = n / 2;
  double d2 = 0.0;
  for (auto it = lo; it != hi; ++it) {
    const Vector3d v = get(*it);
    m.mean += v;
    (it - lo < h ? m.first : m.second) += v;
    m.peak = std::max(m.peak, v.cwiseAbs().maxCoeff());
    if (it != lo) d2 += (v - get(*(it - 1))).squaredNorm();
  }
  m.mean /= static_cast<double>(n);
  m.first /= static_cast<double>(h);
  m.second /= static_cast<double>(n - h);
  m.sigma = std::sqrt(d2 / (2.0 * 3.0 * static_cast<double>(n - 1)));
  return m;
}

// Largest per-axis standard deviation of the gyro about the window mean, over
// consecutive windows of `window` samples (a shorter rest at the end is left out).
double maxWindowSpread(Samples::const_iterator lo, Samples::const_iterator hi, long window) {
  double worst = 0.0;
  for (auto start = lo; hi - start >= window; start += window) {
    Vector3d sum = Vector3d::Zero();
    double sq = 0.0;
    for (auto it = start; it != start + window; ++it) {
      sum += it->gyro;
      sq += it->gyro.squaredNorm();
    }
    const double var = (sq - sum.squaredNorm() / window) / (3.0 * (window - 1));
    worst = std::max(worst, std::sqrt(std::max(var, 0.0)));
  }
  return worst;
}

}  // namespace

StaticStats staticStats(const CalibrationSession& s, int segment, const CalibrationOptions& o) {
  const SessionSegment& g = s.segments[segment];
  StaticStats st;
  st.segment = segment;
  st.time = 0.5 * (toSeconds(g.start) + toSeconds(g.end));
  st.has_normal = g.has_normal;
  st.normal = g.up_normal;
  std::ostringstream why;
  for (std::size_t j = 0; j < s.imu.size(); ++j) {
    const auto [lo, hi] = range(s.imu[j], g.start, g.end);
    const long n = hi - lo;
    st.samples.push_back(static_cast<int>(n));
    if (n < 20) {
      why << imuName(s, static_cast<int>(j)) << " has only " << n << " samples; ";
      st.accel.emplace_back(Vector3d::Zero());
      st.gyro.emplace_back(Vector3d::Zero());
      st.accel_sigma.push_back(0.0);
      st.gyro_sigma.push_back(0.0);
      continue;
    }
    const Moments a = moments(lo, hi, [](const nav::ImuMeasurement& m) { return m.accel; });
    const Moments w = moments(lo, hi, [](const nav::ImuMeasurement& m) { return m.gyro; });
    st.accel.push_back(a.mean);
    st.gyro.push_back(w.mean);
    st.accel_sigma.push_back(a.sigma);
    st.gyro_sigma.push_back(w.sigma);
    const std::string name = imuName(s, static_cast<int>(j));
    if (s.accel_range > 0.0 && a.peak >= 0.999 * s.accel_range) why << name << " accelerometer saturated; ";
    if (s.gyro_range > 0.0 && w.peak >= 0.999 * s.gyro_range) why << name << " gyroscope saturated; ";
    // Moving during a "static" label, per sensor, where motion shows: the
    // accelerometer direction (half-segment means, against their noise) and
    // the gyro spread in 1 s windows (against its white noise; blind to the
    // bias and its drift, unlike a comparison of gyro means).
    const double half = 2.0 / std::sqrt(static_cast<double>(n));
    const double turn = (a.second.normalized() - a.first.normalized()).norm();
    const double da = turn / (a.sigma / a.mean.norm() * half);
    if (da > o.motion_sigmas) {
      why << name << " accelerometer direction changed by " << turn * 1e3
          << " mrad between the segment halves (" << da << " x its noise): moved; ";
    }
    const long window = std::max<long>(5, std::lround(s.imu_rate_hz));
    const double spread = maxWindowSpread(lo, hi, window) / w.sigma;
    if (spread > s.detection.gyro_ratio) {
      why << name << " gyroscope spread in a 1 s window " << spread
          << " x its white noise (limit " << s.detection.gyro_ratio << "): moved; ";
    }
  }
  st.flag = why.str();
  if (!st.flag.empty()) st.flag.resize(st.flag.size() - 2);
  return st;
}

GyroRun gyroRun(const Samples& samples, Timestamp t0, Timestamp t1, double nominal_dt) {
  const auto [lo, hi] = range(samples, t0, t1);
  GyroRun r;
  Timestamp prev = t0;
  for (auto it = lo; it != hi; ++it) {
    r.w.push_back(it->gyro);
    r.dt.push_back(std::min(toSeconds(it->t - prev), 2.0 * nominal_dt));
    prev = it->t;
  }
  return r;
}

}  // namespace imanav::calibration::detail
