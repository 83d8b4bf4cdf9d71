#include "imanav/calibration/calibrator.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "detail.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::calibration {
namespace {

using detail::StaticStats;
using Eigen::Vector3d;

void validate(const CalibrationSession& s) {
  if (s.imu.empty()) throw CalibrationError("the session has no IMU data");
  for (std::size_t j = 0; j < s.imu.size(); ++j) {
    if (s.imu[j].empty()) throw CalibrationError("IMU" + std::to_string(j) + " has no samples");
  }
  if (s.reference_imu < 0 || s.reference_imu >= static_cast<int>(s.imu.size())) {
    throw CalibrationError("reference_imu out of range");
  }
  if (!(s.imu_rate_hz > 0.0) || !(s.gravity > 0.0)) throw CalibrationError("imu rate and gravity must be positive");
}

double smallestEigenvalue(const std::vector<Vector3d>& dirs) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const Vector3d& d : dirs) s += d.normalized() * d.normalized().transpose() / static_cast<double>(dirs.size());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s).eigenvalues().minCoeff();
}

std::string flaggedSummary(const std::vector<StaticStats>& st, const std::vector<std::string>& flags,
                           const CalibrationSession& s) {
  std::ostringstream o;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (!flags[i].empty()) {
      o << "\n  static segment " << st[i].segment << " (" << toSeconds(s.segments[st[i].segment].start) << " s .. "
        << toSeconds(s.segments[st[i].segment].end) << " s): " << flags[i];
    }
  }
  return o.str();
}

// Largest |component| of IMU j's gyro over (t0, t1].
double gyroPeak(const std::vector<nav::ImuMeasurement>& v, Timestamp t0, Timestamp t1) {
  double peak = 0.0;
  for (const auto& m : v) {
    if (m.t > t0 && m.t <= t1) peak = std::max(peak, m.gyro.cwiseAbs().maxCoeff());
  }
  return peak;
}

void setTriad(nav::SensorTriadErrors& t, const Vector3d& k, const Vector3d& theta, const Vector3d& b, bool reference) {
  t.scale = k;
  t.bias = b;
  (reference ? t.nonorthogonality : t.misalignment) = theta;
}

}  // namespace

CalibrationResult calibrateArray(const CalibrationSession& s, const CalibrationOptions& o) {
  validate(s);
  const int imus = static_cast<int>(s.imu.size()), ref = s.reference_imu;
  const double dt = 1.0 / s.imu_rate_hz;
  std::vector<StaticStats> st;
  for (int i = 0; i < static_cast<int>(s.segments.size()); ++i) {
    if (s.segments[i].kind == SegmentKind::kStatic) st.push_back(detail::staticStats(s, i, o));
  }
  const int n = static_cast<int>(st.size());
  std::vector<std::string> flags(n), rot_flags(n);
  for (int i = 0; i < n; ++i) flags[i] = st[i].flag;
  for (int i = 0; i + 1 < n; ++i) {
    const Timestamp t0 = s.segments[st[i].segment].end, t1 = s.segments[st[i + 1].segment].start;
    if (toSeconds(t1 - t0) > o.max_gap) rot_flags[i] = "too long to integrate";
    for (int j = 0; j < imus && s.gyro_range > 0.0; ++j) {
      if (gyroPeak(s.imu[j], t0, t1) >= 0.999 * s.gyro_range) rot_flags[i] = "IMU" + std::to_string(j) + " gyroscope saturated";
    }
  }

  const detail::EarthRate earth{s.has_latitude ? nav::wgs84::kOmegaIe * std::sin(s.latitude) : 0.0,
                                nav::wgs84::kOmegaIe * (s.has_latitude ? std::cos(s.latitude) : 1.0) / std::sqrt(2.0)};
  CalibrationResult res;
  detail::AccelFit accel;
  std::vector<detail::GyroFit> gyro;
  std::vector<int> used, rot_index(n, -1);
  for (int iteration = 0;; ++iteration) {
    used.clear();
    std::vector<const StaticStats*> pos;
    std::vector<Vector3d> dirs;
    int normals = 0;
    for (int i = 0; i < n; ++i) {
      if (!flags[i].empty()) continue;
      used.push_back(i);
      pos.push_back(&st[i]);
      dirs.push_back(st[i].accel[ref]);
      normals += st[i].has_normal ? 1 : 0;
    }
    const int need = normals == static_cast<int>(used.size()) ? std::min(6, o.min_positions) : o.min_positions;
    if (static_cast<int>(used.size()) < need) {
      throw CalibrationError("too few usable static positions: " + std::to_string(used.size()) + " of " +
                             std::to_string(n) + " (need at least " + std::to_string(need) + ")" +
                             flaggedSummary(st, flags, s));
    }
    const double spread = smallestEigenvalue(dirs);
    if (spread < o.min_spread) {
      throw CalibrationError("degenerate orientations: the gravity directions of the static positions lie (nearly) in a "
                             "plane or on a line (smallest eigenvalue of mean(u u^T) " + std::to_string(spread) +
                             ", need >= " + std::to_string(o.min_spread) + "); tilt the array out of that plane");
    }
    accel = detail::fitAccelerometers(pos, ref, s.gravity, s.normal_std);
    bool changed = false;
    const double med = std::max(detail::median(accel.normalized), 1.0);
    for (std::size_t p = 0; p < used.size(); ++p) {
      if (accel.normalized[p] > o.outlier_factor * med) {
        flags[used[p]] = "accelerometer residual " + std::to_string(accel.normalized[p] / med) +
                         " x the median: disturbed or moving";
        changed = true;
      }
    }
    if (changed && iteration < 4) continue;

    std::vector<std::vector<detail::Rotation>> rot(imus);
    std::vector<Vector3d> axes;
    std::fill(rot_index.begin(), rot_index.end(), -1);
    for (std::size_t p = 0; p + 1 < used.size(); ++p) {
      const int a = used[p], b = used[p + 1];
      if (b != a + 1 || !rot_flags[a].empty()) continue;
      const Timestamp t0 = s.segments[st[a].segment].end, t1 = s.segments[st[b].segment].start;
      rot_index[a] = static_cast<int>(rot[0].size());
      for (int j = 0; j < imus; ++j) {
        rot[j].push_back({static_cast<int>(p), static_cast<int>(p + 1), detail::gyroRun(s.imu[j], t0, t1, dt)});
      }
      Vector3d angle = Vector3d::Zero();
      const detail::GyroRun& r = rot[ref].back().run;
      for (std::size_t i = 0; i < r.w.size(); ++i) angle += (r.w[i] - st[a].gyro[ref]) * r.dt[i];
      axes.push_back(angle);
    }
    if (axes.size() < 3) {
      throw CalibrationError("gyroscopes: only " + std::to_string(axes.size()) +
                             " usable rotations between consecutive static positions (need at least 3)");
    }
    if (smallestEigenvalue(axes) < 0.5 * o.min_spread) {
      throw CalibrationError("degenerate rotations: all rotation axes are (nearly) parallel or coplanar, the gyro "
                             "scale factors of the other axes are not observable");
    }
    std::vector<double> dir_sig;
    std::vector<double> arw;
    for (const StaticStats* p : pos) {
      for (int j = 0; j < imus; ++j) {
        dir_sig.push_back(p->accel_sigma[j] / std::sqrt(static_cast<double>(p->samples[j])) / s.gravity);
        arw.push_back(p->gyro_sigma[j] * std::sqrt(dt));
      }
    }
    const double dsig = detail::median(dir_sig) * std::max(1.0, accel.sigma) / std::sqrt(static_cast<double>(imus));
    gyro.clear();
    for (int j = 0; j < imus; ++j) gyro.push_back(detail::fitGyroscope(j, pos, accel.up, rot[j], dsig, detail::median(arw), earth));

    std::vector<double> worst(used.size(), 0.0), worst_rot(axes.size(), 0.0);
    for (const auto& g : gyro) {
      for (std::size_t p = 0; p < used.size(); ++p) worst[p] = std::max(worst[p], g.static_normalized[p]);
      for (std::size_t k = 0; k < axes.size(); ++k) worst_rot[k] = std::max(worst_rot[k], g.rotation_normalized[k]);
    }
    const double gmed = std::max(detail::median(worst), 1.0), rmed = std::max(detail::median(worst_rot), 1.0);
    for (std::size_t p = 0; p < used.size(); ++p) {
      if (worst[p] > o.outlier_factor * gmed) {
        flags[used[p]] = "gyroscope residual " + std::to_string(worst[p] / gmed) + " x the median: rotating while labelled static";
        changed = true;
      }
    }
    for (int a = 0; a < n; ++a) {
      if (rot_index[a] >= 0 && worst_rot[rot_index[a]] > o.outlier_factor * rmed) {
        rot_flags[a] = "rotation residual " + std::to_string(worst_rot[rot_index[a]] / rmed) + " x the median";
        changed = true;
      }
    }
    if (!changed) break;
    if (iteration >= 4) {
      res.warnings.push_back("outlier rejection did not settle after 5 passes");
      break;
    }
  }

  res.estimate.reference_imu = ref;
  res.estimate.imus.resize(imus);
  for (int j = 0; j < imus; ++j) {
    res.estimate.names.push_back(j < static_cast<int>(s.imu_names.size()) ? s.imu_names[j] : "IMU" + std::to_string(j));
    setTriad(res.estimate.imus[j].accel, accel.k[j], accel.theta[j], accel.bias[j], j == ref);
    setTriad(res.estimate.imus[j].gyro, gyro[j].k, gyro[j].theta, gyro[j].bias, j == ref);
    res.accel_std.push_back(accel.std[j]);
    res.gyro_std.push_back(gyro[j].std);
  }
  int normals = 0;
  for (int i : used) normals += st[i].has_normal ? 1 : 0;
  res.frame_from_normals = normals >= 3;
  if (!res.frame_from_normals) {
    res.warnings.push_back("no face normals: the array frame is the reference accelerometer triad (its "
                           "non-orthogonality is not observable and is reported as 0)");
  }
  res.used_positions = static_cast<int>(used.size());
  res.accel_sigma = accel.sigma;
  for (const auto& g : gyro) res.gyro_sigma = std::max(res.gyro_sigma, g.sigma);
  for (int i = 0; i < n; ++i) {
    PositionReport r;
    r.segment = st[i].segment;
    r.start = toSeconds(s.segments[r.segment].start);
    r.end = toSeconds(s.segments[r.segment].end);
    r.flag = flags[i];
    r.rotation_flag = i + 1 < n ? rot_flags[i] : "";
    const auto it = std::find(used.begin(), used.end(), i);
    if (it != used.end()) {
      const std::size_t p = static_cast<std::size_t>(it - used.begin());
      r.accel_rms = accel.rms[p];
      double g2 = 0.0, r2 = 0.0;
      for (const auto& g : gyro) {
        g2 += g.static_rms[p] * g.static_rms[p] / imus;
        if (rot_index[i] >= 0) r2 += g.rotation_rms[rot_index[i]] * g.rotation_rms[rot_index[i]] / imus;
      }
      r.gyro_rms = std::sqrt(g2);
      r.rotation_rms = std::sqrt(r2);
    }
    if (rot_index[i] >= 0) ++res.used_rotations;
    else if (i + 1 < n && r.rotation_flag.empty()) r.rotation_flag = "not used (a neighbouring position is flagged)";
    res.positions.push_back(r);
  }
  return res;
}

}  // namespace imanav::calibration
