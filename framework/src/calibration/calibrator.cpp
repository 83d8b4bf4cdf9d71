#include "imanav/calibration/calibrator.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "detail.hpp"
#include "imanav/calibration/mounting.hpp"
#include "imanav/calibration/segment_detection.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::calibration {

std::string imuName(const CalibrationSession& s, int j) {
  return j >= 0 && j < static_cast<int>(s.imu_names.size()) ? s.imu_names[j] : "IMU" + std::to_string(j);
}

namespace {

using detail::StaticStats;
using Eigen::Vector3d;

void validate(const CalibrationSession& s) {
  if (s.imu.empty()) throw CalibrationError("the session has no IMU data");
  for (std::size_t j = 0; j < s.imu.size(); ++j) {
    if (s.imu[j].empty()) throw CalibrationError(imuName(s, static_cast<int>(j)) + " has no samples");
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

// ---- steps of calibrateArray -----------------------------------------------

// The static segments; a non-empty flag excludes a position, or the rotation
// from it to the next one.
struct Positions {
  std::vector<StaticStats> st;
  std::vector<std::string> flags, rot_flags;
  int size() const { return static_cast<int>(st.size()); }
};

Positions staticPositions(const CalibrationSession& s, const CalibrationOptions& o) {
  Positions p;
  for (int i = 0; i < static_cast<int>(s.segments.size()); ++i) {
    if (s.segments[i].kind == SegmentKind::kStatic) p.st.push_back(detail::staticStats(s, i, o));
  }
  const int n = p.size(), imus = static_cast<int>(s.imu.size());
  p.flags.resize(n);
  p.rot_flags.resize(n);
  for (int i = 0; i < n; ++i) p.flags[i] = p.st[i].flag;
  for (int i = 0; i + 1 < n; ++i) {
    const Timestamp t0 = s.segments[p.st[i].segment].end, t1 = s.segments[p.st[i + 1].segment].start;
    if (toSeconds(t1 - t0) > o.max_gap) p.rot_flags[i] = "too long to integrate";
    for (int j = 0; j < imus && s.gyro_range > 0.0; ++j) {
      if (gyroPeak(s.imu[j], t0, t1) >= 0.999 * s.gyro_range) p.rot_flags[i] = imuName(s, j) + " gyroscope saturated";
    }
  }
  return p;
}

// One pass of the fit: the positions not flagged, the rotations between
// consecutive ones, and the sensors fitted to them.
struct Fit {
  std::vector<int> used;                // indices of the usable positions
  std::vector<const StaticStats*> pos;  // their statistics
  detail::AccelFit accel;
  std::vector<std::vector<detail::Rotation>> rot;  // per IMU
  std::vector<Vector3d> axes;                      // per rotation, the reference IMU's angle
  std::vector<int> rot_index;                      // per position: its rotation to the next, or -1
  std::vector<detail::GyroFit> gyro;               // per IMU
};

// Throws when too few positions are usable or their gravity directions are degenerate.
void selectPositions(const CalibrationSession& s, const CalibrationOptions& o, const Positions& p, Fit& fit) {
  fit.used.clear();
  fit.pos.clear();
  std::vector<Vector3d> dirs;
  int normals = 0;
  for (int i = 0; i < p.size(); ++i) {
    if (!p.flags[i].empty()) continue;
    fit.used.push_back(i);
    fit.pos.push_back(&p.st[i]);
    dirs.push_back(p.st[i].accel[s.reference_imu]);
    normals += p.st[i].has_normal ? 1 : 0;
  }
  const int need = normals == static_cast<int>(fit.used.size()) ? std::min(6, o.min_positions) : o.min_positions;
  if (static_cast<int>(fit.used.size()) < need) {
    throw CalibrationError("too few usable static positions: " + std::to_string(fit.used.size()) + " of " +
                           std::to_string(p.size()) + " (need at least " + std::to_string(need) + ")" +
                           flaggedSummary(p.st, p.flags, s));
  }
  const double spread = smallestEigenvalue(dirs);
  if (spread < o.min_spread) {
    throw CalibrationError("degenerate orientations: the gravity directions of the static positions lie (nearly) in a "
                           "plane or on a line (smallest eigenvalue of mean(u u^T) " + std::to_string(spread) +
                           ", need >= " + std::to_string(o.min_spread) + "); tilt the array out of that plane");
  }
}

// Flags the positions whose accelerometer residual stands out; true if any.
bool flagAccelOutliers(const Fit& fit, const CalibrationOptions& o, Positions& p) {
  bool changed = false;
  const double med = std::max(detail::median(fit.accel.normalized), 1.0);
  for (std::size_t k = 0; k < fit.used.size(); ++k) {
    if (fit.accel.normalized[k] > o.outlier_factor * med) {
      p.flags[fit.used[k]] = "accelerometer residual " + std::to_string(fit.accel.normalized[k] / med) +
                             " x the median: disturbed or moving";
      changed = true;
    }
  }
  return changed;
}

// The rotations between consecutive usable positions; throws when there are
// too few or their axes are degenerate.
void selectRotations(const CalibrationSession& s, const CalibrationOptions& o, const Positions& p, double dt, Fit& fit) {
  const int imus = static_cast<int>(s.imu.size()), ref = s.reference_imu;
  fit.rot.assign(imus, {});
  fit.axes.clear();
  fit.rot_index.assign(p.size(), -1);
  for (std::size_t k = 0; k + 1 < fit.used.size(); ++k) {
    const int a = fit.used[k], b = fit.used[k + 1];
    const Timestamp t0 = s.segments[p.st[a].segment].end, t1 = s.segments[p.st[b].segment].start;
    // A flagged position between two usable ones is integrated through
    // (the gyro sees all of its motion) unless it saturated.
    bool usable = toSeconds(t1 - t0) <= o.max_gap;
    for (int i = a; i < b && usable; ++i) usable = p.rot_flags[i].empty();
    for (int i = a + 1; i < b && usable; ++i) usable = p.flags[i].find("saturated") == std::string::npos;
    if (!usable) continue;
    fit.rot_index[a] = static_cast<int>(fit.rot[0].size());
    for (int j = 0; j < imus; ++j) {
      fit.rot[j].push_back({static_cast<int>(k), static_cast<int>(k + 1), detail::gyroRun(s.imu[j], t0, t1, dt)});
    }
    Vector3d angle = Vector3d::Zero();
    const detail::GyroRun& r = fit.rot[ref].back().run;
    for (std::size_t i = 0; i < r.w.size(); ++i) angle += (r.w[i] - p.st[a].gyro[ref]) * r.dt[i];
    fit.axes.push_back(angle);
  }
  if (fit.axes.size() < 3) {
    throw CalibrationError("gyroscopes: only " + std::to_string(fit.axes.size()) +
                           " usable rotations between consecutive static positions (need at least 3); "
                           "hint: the gyro files must be in rad/s, and the rotations short (< " +
                           std::to_string(static_cast<int>(o.max_gap)) + " s) and unsaturated");
  }
  if (smallestEigenvalue(fit.axes) < 0.5 * o.min_spread) {
    throw CalibrationError("degenerate rotations: all rotation axes are (nearly) parallel or coplanar, the gyro "
                           "scale factors of the other axes are not observable");
  }
}

// Each IMU's gyroscope, weighted by the noise of the static segments.
void fitGyroscopes(const CalibrationSession& s, double dt, const detail::EarthRate& earth,
                   const std::vector<Eigen::Matrix3d>& mounting, Fit& fit) {
  const int imus = static_cast<int>(s.imu.size());
  std::vector<double> dir_sig;
  std::vector<double> arw;
  for (const StaticStats* p : fit.pos) {
    for (int j = 0; j < imus; ++j) {
      dir_sig.push_back(p->accel_sigma[j] / std::sqrt(static_cast<double>(p->samples[j])) / s.gravity);
      arw.push_back(p->gyro_sigma[j] * std::sqrt(dt));
    }
  }
  const double dsig = detail::median(dir_sig) * std::max(1.0, fit.accel.sigma) / std::sqrt(static_cast<double>(imus));
  fit.gyro.clear();
  for (int j = 0; j < imus; ++j) {
    fit.gyro.push_back(
        detail::fitGyroscope(j, fit.pos, fit.accel.up, fit.rot[j], dsig, detail::median(arw), earth, mounting[j]));
  }
}

// Flags the positions and rotations whose worst gyroscope residual stands out; true if any.
bool flagGyroOutliers(const Fit& fit, const CalibrationOptions& o, Positions& p) {
  bool changed = false;
  std::vector<double> worst(fit.used.size(), 0.0), worst_rot(fit.axes.size(), 0.0);
  for (const auto& g : fit.gyro) {
    for (std::size_t k = 0; k < fit.used.size(); ++k) worst[k] = std::max(worst[k], g.static_normalized[k]);
    for (std::size_t k = 0; k < fit.axes.size(); ++k) worst_rot[k] = std::max(worst_rot[k], g.rotation_normalized[k]);
  }
  const double gmed = std::max(detail::median(worst), 1.0), rmed = std::max(detail::median(worst_rot), 1.0);
  for (std::size_t k = 0; k < fit.used.size(); ++k) {
    if (worst[k] > o.outlier_factor * gmed) {
      p.flags[fit.used[k]] = "gyroscope residual " + std::to_string(worst[k] / gmed) + " x the median: rotating while labelled static";
      changed = true;
    }
  }
  for (int a = 0; a < p.size(); ++a) {
    if (fit.rot_index[a] >= 0 && worst_rot[fit.rot_index[a]] > o.outlier_factor * rmed) {
      p.rot_flags[a] = "rotation residual " + std::to_string(worst_rot[fit.rot_index[a]] / rmed) + " x the median";
      changed = true;
    }
  }
  return changed;
}

// The estimate and its quality from the final fit.
void reportEstimate(const CalibrationSession& s, const Positions& p, const Fit& fit, CalibrationResult& res) {
  const int imus = static_cast<int>(s.imu.size()), ref = s.reference_imu;
  res.estimate.reference_imu = ref;
  res.estimate.imus.resize(imus);
  for (int j = 0; j < imus; ++j) {
    res.estimate.names.push_back(imuName(s, j));
    setTriad(res.estimate.imus[j].accel, fit.accel.k[j], fit.accel.theta[j], fit.accel.bias[j], j == ref);
    setTriad(res.estimate.imus[j].gyro, fit.gyro[j].k, fit.gyro[j].theta, fit.gyro[j].bias, j == ref);
    res.accel_std.push_back(fit.accel.std[j]);
    res.gyro_std.push_back(fit.gyro[j].std);
  }
  int normals = 0;
  for (int i : fit.used) normals += p.st[i].has_normal ? 1 : 0;
  res.frame_from_normals = normals >= 3;
  if (!res.frame_from_normals) {
    res.warnings.push_back("no face normals: the array frame is the reference accelerometer triad (its "
                           "non-orthogonality is not observable and is reported as 0)");
  }
  res.used_positions = static_cast<int>(fit.used.size());
  res.accel_sigma = fit.accel.sigma;
  for (const auto& g : fit.gyro) res.gyro_sigma = std::max(res.gyro_sigma, g.sigma);
}

// True when position i lies inside a rotation between two usable positions.
bool throughRotation(const Fit& fit, int i) {
  for (std::size_t k = 0; k + 1 < fit.used.size(); ++k) {
    if (fit.used[k] < i && i < fit.used[k + 1]) return fit.rot_index[fit.used[k]] >= 0;
  }
  return false;
}

// Per static position: its flags and residuals.
void reportPositions(const CalibrationSession& s, const Positions& p, const Fit& fit, CalibrationResult& res) {
  const int n = p.size(), imus = static_cast<int>(s.imu.size());
  for (int i = 0; i < n; ++i) {
    PositionReport r;
    r.segment = p.st[i].segment;
    r.start = toSeconds(s.segments[r.segment].start);
    r.end = toSeconds(s.segments[r.segment].end);
    r.flag = p.flags[i];
    r.rotation_flag = i + 1 < n ? p.rot_flags[i] : "";
    const auto it = std::find(fit.used.begin(), fit.used.end(), i);
    if (it != fit.used.end()) {
      const std::size_t k = static_cast<std::size_t>(it - fit.used.begin());
      r.accel_rms = fit.accel.rms[k];
      double g2 = 0.0, r2 = 0.0;
      for (const auto& g : fit.gyro) {
        g2 += g.static_rms[k] * g.static_rms[k] / imus;
        if (fit.rot_index[i] >= 0) r2 += g.rotation_rms[fit.rot_index[i]] * g.rotation_rms[fit.rot_index[i]] / imus;
      }
      r.gyro_rms = std::sqrt(g2);
      r.rotation_rms = std::sqrt(r2);
    }
    if (fit.rot_index[i] >= 0) {
      ++res.used_rotations;
    } else if (i + 1 < n && r.rotation_flag.empty()) {
      r.rotation_flag = throughRotation(fit, i) ? "integrated through, from the previous to the next usable position"
                                                : "not used (a neighbouring position is flagged)";
    }
    res.positions.push_back(r);
  }
}


// ---- units, mounting, plausibility -------------------------------------------

double medianNorm(const std::vector<nav::ImuMeasurement>& v, bool gyro) {
  std::vector<double> n;
  n.reserve(v.size());
  for (const auto& m : v) n.push_back((gyro ? m.gyro : m.accel).norm());
  return detail::median(n);
}

// Data in g or deg/s instead of SI: a hint before anything is fitted.
void checkUnits(const CalibrationSession& s) {
  for (int j = 0; j < static_cast<int>(s.imu.size()); ++j) {
    const double a = medianNorm(s.imu[j], false), w = medianNorm(s.imu[j], true);
    const std::string who = imuName(s, j);
    if (std::abs(a - s.gravity) > 0.3 * s.gravity) {
      throw CalibrationError(who + ": the accelerometer norm is " + std::to_string(a) + " at rest (median), not g = " +
                             std::to_string(s.gravity) + " m/s^2; hint: the files must be in m/s^2" +
                             (std::abs(a - 1.0) < 0.3 ? " (these values look like g: multiply by 9.81)" : ""));
    }
    double peak = 0.0;
    for (const auto& m : s.imu[j]) peak = std::max(peak, m.gyro.cwiseAbs().maxCoeff());
    const bool beyond_range = s.gyro_range > 0.0 && peak > 1.5 * s.gyro_range;
    if (w > 0.35 || beyond_range) {
      throw CalibrationError(who + ": the gyroscope reads " + std::to_string(w) + " rad/s at rest (median norm), peak " +
                             std::to_string(peak) + " rad/s" +
                             (beyond_range ? " (beyond gyro_range " + std::to_string(s.gyro_range) + " rad/s)" : "") +
                             "; hint: the files must be in rad/s (values in deg/s are 57.3 x too large)");
    }
  }
}

std::string degrees(const Eigen::Vector3d& v) {
  std::ostringstream o;
  const Eigen::Vector3d d = (v * (180.0 / M_PI)).unaryExpr([](double x) { return std::abs(x) < 1e-9 ? 0.0 : x; });
  o << "[" << d.x() << ", " << d.y() << ", " << d.z() << "] deg";
  return o.str();
}

// Per IMU, R = R_(i)^(j) of eq. (1): given in the session, or from the Kabsch
// fit of its static mean specific forces to the reference IMU's: the nearest
// signed axis permutation when the fit is within max_mounting_deviation of it,
// else the fit itself (a general rotation; the fine misalignment is then
// relative to it). A given rotation the data contradict by more than
// max_mounting_deviation is an error.
std::vector<Eigen::Matrix3d> coarseMountings(const CalibrationSession& s, const CalibrationOptions& o,
                                             CalibrationResult& res) {
  const int imus = static_cast<int>(s.imu.size()), ref = s.reference_imu;
  const auto given = [&](int j) -> const std::optional<Eigen::Matrix3d>& {
    static const std::optional<Eigen::Matrix3d> none;
    return j < static_cast<int>(s.rotation_from_reference.size()) ? s.rotation_from_reference[j] : none;
  };
  std::vector<Eigen::Matrix3d> out(imus, Eigen::Matrix3d::Identity());
  for (int j = 0; j < imus; ++j) out[j] = given(j).value_or(Eigen::Matrix3d::Identity());
  std::vector<std::vector<Vector3d>> means(imus);
  for (int i = 0; i < static_cast<int>(s.segments.size()); ++i) {
    if (s.segments[i].kind != SegmentKind::kStatic) continue;
    const StaticStats st = detail::staticStats(s, i, o);
    if (*std::min_element(st.samples.begin(), st.samples.end()) < 20) continue;
    for (int j = 0; j < imus; ++j) means[j].push_back(st.accel[j]);
  }
  if (means[ref].size() < 3 || smallestEigenvalue(means[ref]) < 0.5 * o.min_spread) return out;
  const double deg = 180.0 / M_PI;
  for (int j = 0; j < imus; ++j) {
    if (j == ref) continue;
    const MountingEstimate m = estimateMounting(means[ref], means[j]);
    std::ostringstream line;
    if (given(j)) {
      const double off = rotationAngle(*given(j), m.fit);
      if (off > o.max_mounting_deviation) {
        std::ostringstream why;
        why << std::fixed << std::setprecision(1) << imuName(s, j)
            << ": the static data contradict the rotation_from_reference given in the session: the measured rotation "
               "is " << off * deg << " deg from the given one (more than " << o.max_mounting_deviation * deg
            << " deg; given [yaw, pitch, roll] = " << degrees(mountingAngles(*given(j))) << ", measured "
            << degrees(mountingAngles(m.fit)) << "); hint: check " << imuName(s, j)
            << "'s rotation_from_reference in session.yaml (R maps reference axes to IMU axes: row i is the IMU's "
               "axis i in the reference axes; angles as the calibration YAML writes them), or leave it out to have it "
               "found from the data";
        throw CalibrationError(why.str());
      }
      line << imuName(s, j) << ": rotation_from_reference [yaw, pitch, roll] = " << degrees(mountingAngles(out[j]))
           << " given in the session (the static data agree within " << off * deg << " deg)";
    } else {
      const bool permutation = m.distance <= o.max_mounting_deviation;
      out[j] = permutation ? m.nearest : m.fit;
      line << imuName(s, j) << ": rotation_from_reference [yaw, pitch, roll] = " << degrees(mountingAngles(out[j]));
      if (permutation) {
        line << " (least-squares fit " << m.distance * deg << " deg from it)";
      } else {
        line << " (a general rotation: the nearest signed axis permutation is " << m.distance * deg
             << " deg away, more than " << o.max_mounting_deviation * deg << " deg)";
      }
    }
    res.mountings.push_back(line.str());
  }
  return out;
}

// Estimates outside physical plausibility (after the coarse mounting) are an error.
void checkPlausibility(const CalibrationSession& s, const CalibrationOptions& o, const CalibrationResult& res) {
  std::ostringstream why;
  const double accel_bias = s.accel_range > 0.0 ? std::min(o.max_accel_bias, s.accel_range) : o.max_accel_bias;
  const double gyro_bias = s.gyro_range > 0.0 ? std::min(o.max_gyro_bias, s.gyro_range) : o.max_gyro_bias;
  for (int j = 0; j < static_cast<int>(res.estimate.imus.size()); ++j) {
    const nav::ImuDeterministicErrors& e = res.estimate.imus[j];
    const bool ref = j == s.reference_imu;
    const auto triad = [&](const char* what, const nav::SensorTriadErrors& t, double bias_limit, const char* unit) {
      const Vector3d theta = ref ? t.nonorthogonality : t.misalignment;
      const std::string who = "\n  " + imuName(s, j) + " " + what;
      if ((t.scale.array() - 1.0).abs().maxCoeff() > o.max_scale_error) {
        why << who << ": scale factors [" << t.scale.transpose() << "] not within 1 +- " << o.max_scale_error;
      }
      if (theta.cwiseAbs().maxCoeff() > o.max_angle) {
        why << who << ": " << (ref ? "non-orthogonality " : "misalignment ") << degrees(theta) << " beyond "
            << o.max_angle * 180.0 / M_PI << " deg";
      }
      if (t.bias.cwiseAbs().maxCoeff() > bias_limit) {
        why << who << ": bias [" << t.bias.transpose() << "] " << unit << " beyond " << bias_limit << " " << unit;
      }
    };
    triad("accelerometer", e.accel, accel_bias, "m/s^2");
    triad("gyroscope", e.gyro, gyro_bias, "rad/s");
  }
  if (!why.str().empty()) {
    throw CalibrationError("implausible estimate (docs/calibration.md, plausibility limits):" + why.str() +
                           "\n  hint: a disturbed session, wrong units or a mounting the coarse rotation did not catch");
  }
}

}  // namespace

// Fits, flags outliers and fits again, at most five times.
CalibrationResult calibrateArray(const CalibrationSession& given, const CalibrationOptions& o) {
  validate(given);
  checkUnits(given);
  CalibrationSession s = given;
  CalibrationResult res;
  if (s.segments.empty()) {
    const DetectedSegments d = detectSegments(s);
    if (d.positions < o.min_positions) {
      throw CalibrationError("too few usable static positions: no segments given, " + d.summary + " (need at least " +
                             std::to_string(o.min_positions) + "); hint: raise detection.gyro_ratio / accel_ratio "
                             "(hand tremor) or lower detection.min_static in session.yaml, or give segments:");
    }
    s.segments = d.segments;
    res.segments_detected = true;
    res.detection = d.summary;
  }
  const std::vector<Eigen::Matrix3d> mounting = coarseMountings(s, o, res);
  const double dt = 1.0 / s.imu_rate_hz;
  Positions p = staticPositions(s, o);
  detail::EarthRate earth;
  earth.known = s.has_latitude;
  earth.vertical = s.has_latitude ? nav::wgs84::kOmegaIe * std::sin(s.latitude) : 0.0;
  earth.horizontal = s.has_latitude ? nav::wgs84::kOmegaIe * std::cos(s.latitude) : 0.0;
  earth.unmodelled = nav::wgs84::kOmegaIe / std::sqrt(2.0);
  Fit fit;
  fit.rot_index.assign(p.size(), -1);
  for (int iteration = 0;; ++iteration) {
    selectPositions(s, o, p, fit);
    fit.accel = detail::fitAccelerometers(fit.pos, s.reference_imu, s.gravity, s.normal_std, mounting,
                                         static_cast<int>(fit.pos.size()) >= o.drift_positions);
    bool changed = flagAccelOutliers(fit, o, p);
    if (changed && iteration < 4) continue;
    selectRotations(s, o, p, dt, fit);
    fitGyroscopes(s, dt, earth, mounting, fit);
    changed = flagGyroOutliers(fit, o, p) || changed;
    if (!changed) break;
    if (iteration >= 4) {
      res.warnings.push_back("outlier rejection did not settle after 5 passes");
      break;
    }
  }
  reportEstimate(s, p, fit, res);
  for (std::size_t j = 0; j < s.imu.size(); ++j) res.estimate.imus[j].rotation_from_reference = mounting[j];
  reportPositions(s, p, fit, res);
  checkPlausibility(s, o, res);
  return res;
}

}  // namespace imanav::calibration
