#include "imanav/calibration/segment_detection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "imanav/calibration/calibrator.hpp"

namespace imanav::calibration {
namespace {

using Eigen::Vector3d;
using Samples = std::vector<nav::ImuMeasurement>;

struct Interval {
  Timestamp start, end;
};

// Per sample i: static when the window [i-h, i+h] of the signal has a spread
// (sum of the three axis variances about the window mean) below ratio^2 x the
// white-noise variance. The noise variance (sum over axes) is the 20 %
// quantile over the recording of the windows' first-difference estimate
// |v_k - v_(k-1)|^2 / 2, which motion can only raise.
template <typename Get>
std::vector<char> quietSamples(const Samples& s, long h, double ratio, Get get) {
  const long n = static_cast<long>(s.size()), w = 2 * h + 1;
  std::vector<char> quiet(n, 0);
  if (n < w + 1) return quiet;
  const Vector3d v0 = get(s.front());
  std::vector<Vector3d> c1(n + 1, Vector3d::Zero());
  std::vector<double> c2(n + 1, 0.0), cd(n + 1, 0.0);
  for (long k = 0; k < n; ++k) {
    const Vector3d v = get(s[k]) - v0;
    c1[k + 1] = c1[k] + v;
    c2[k + 1] = c2[k] + v.squaredNorm();
    cd[k + 1] = cd[k] + (k > 0 ? (get(s[k]) - get(s[k - 1])).squaredNorm() : 0.0);
  }
  std::vector<double> spread(n, 0.0), diff;
  for (long i = h; i + h < n; ++i) {
    const long lo = i - h, hi = i + h + 1;
    const Vector3d sum = c1[hi] - c1[lo];
    spread[i] = std::max(0.0, (c2[hi] - c2[lo] - sum.squaredNorm() / w) / (w - 1));
    if ((i - h) % std::max<long>(1, h / 2) == 0) diff.push_back((cd[hi] - cd[lo + 1]) / (2.0 * (w - 1)));
  }
  const auto q = diff.begin() + static_cast<long>(0.2 * static_cast<double>(diff.size()));
  std::nth_element(diff.begin(), q, diff.end());
  const double limit = ratio * ratio * std::max(*q, 1e-20);
  for (long i = h; i + h < n; ++i) quiet[i] = spread[i] <= limit ? 1 : 0;
  return quiet;
}

// Runs of quiet windows as intervals: a run of window centres i0..i1 covers
// the samples i0-h..i1+h, the interval (t_(i0-h) - dt, t_(i1+h)].
std::vector<Interval> runs(const Samples& s, const std::vector<char>& quiet, long h, Timestamp dt) {
  std::vector<Interval> out;
  const long n = static_cast<long>(s.size());
  for (long i = 0; i < n;) {
    if (!quiet[i]) {
      ++i;
      continue;
    }
    long k = i;
    while (k + 1 < n && quiet[k + 1]) ++k;
    const long first = std::max(0L, i - h), last = std::min(n - 1, k + h);
    out.push_back({first > 0 ? s[first - 1].t : s[first].t - dt, s[last].t});
    i = k + 1;
  }
  return out;
}

std::vector<Interval> intersect(const std::vector<Interval>& a, const std::vector<Interval>& b) {
  std::vector<Interval> out;
  for (std::size_t i = 0, k = 0; i < a.size() && k < b.size();) {
    const Timestamp lo = std::max(a[i].start, b[k].start), hi = std::min(a[i].end, b[k].end);
    if (hi > lo) out.push_back({lo, hi});
    (a[i].end < b[k].end ? i : k) += 1;
  }
  return out;
}

void check(double v, const char* what) {
  if (!(v > 0.0)) throw CalibrationError(std::string("detection: ") + what + " must be positive");
}

}  // namespace

DetectedSegments detectSegments(const CalibrationSession& s) {
  const DetectionParams& p = s.detection;
  check(p.window, "window");
  check(p.gyro_ratio, "gyro_ratio");
  check(p.accel_ratio, "accel_ratio");
  check(p.min_static, "min_static");
  if (!(p.margin >= 0.0)) throw CalibrationError("detection: margin must not be negative");
  const long h = std::max<long>(2, std::lround(0.5 * p.window * s.imu_rate_hz));
  const Timestamp dt = fromSeconds(1.0 / s.imu_rate_hz), margin = fromSeconds(p.margin);
  std::vector<Interval> common;
  for (std::size_t j = 0; j < s.imu.size(); ++j) {
    std::vector<char> g = quietSamples(s.imu[j], h, p.gyro_ratio, [](const nav::ImuMeasurement& m) { return m.gyro; });
    const std::vector<char> a =
        quietSamples(s.imu[j], h, p.accel_ratio, [](const nav::ImuMeasurement& m) { return m.accel; });
    for (std::size_t i = 0; i < g.size(); ++i) g[i] = g[i] && a[i];
    const std::vector<Interval> r = runs(s.imu[j], g, h, dt);
    common = j == 0 ? r : intersect(common, r);
  }
  DetectedSegments out;
  for (const Interval& i : common) {
    const Interval t{i.start + margin, i.end - margin};
    if (toSeconds(t.end - t.start) < p.min_static) continue;
    if (!out.segments.empty()) out.segments.push_back({SegmentKind::kRotation, out.segments.back().end, t.start});
    out.segments.push_back({SegmentKind::kStatic, t.start, t.end});
    const double d = toSeconds(t.end - t.start);
    out.shortest = out.positions == 0 ? d : std::min(out.shortest, d);
    out.longest = std::max(out.longest, d);
    ++out.positions;
  }
  out.rotations = std::max(0, out.positions - 1);
  char line[400];
  std::snprintf(line, sizeof line,
                "found %d static positions of %.1f-%.1f s and %d rotations (thresholds: window %.3g s, gyro and "
                "accelerometer spread below %.3g and %.3g x their noise sigma on every IMU, at least %.3g s, "
                "margin %.3g s)",
                out.positions, out.shortest, out.longest, out.rotations, p.window, p.gyro_ratio, p.accel_ratio,
                p.min_static, p.margin);
  out.summary = line;
  return out;
}

}  // namespace imanav::calibration
