#include "imanav/calibration/session_sim.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "imanav/base/gaussian.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/imu_noise.hpp"

namespace imanav::calibration {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

// Greedy tour over the faces: always the closest remaining normal next.
std::vector<Vector3d> tour(std::vector<Vector3d> normals) {
  std::vector<Vector3d> out;
  out.push_back(normals.front());
  normals.erase(normals.begin());
  while (!normals.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < normals.size(); ++i) {
      if (normals[i].dot(out.back()) > normals[best].dot(out.back())) best = i;
    }
    out.push_back(normals[best]);
    normals.erase(normals.begin() + static_cast<long>(best));
  }
  return out;
}

// C2 smooth 0 -> 1 profile and its derivative w.r.t. tau.
double smooth(double x) { return x * x * x * (10.0 + x * (-15.0 + 6.0 * x)); }

struct Pose {
  Quaterniond q_nb;
  Vector3d w_nb_b;  // body rate w.r.t. the local level frame
};

// Piecewise motion: static at q[p] for the dwell, then rotation by phi[p].
class SessionMotion {
 public:
  SessionMotion(std::vector<Quaterniond> q, std::vector<Vector3d> phi, Timestamp dwell, Timestamp rot)
      : q_(std::move(q)), phi_(std::move(phi)), dwell_(dwell), rot_(rot) {}
  Timestamp duration() const { return static_cast<Timestamp>(q_.size()) * dwell_ + static_cast<Timestamp>(phi_.size()) * rot_; }
  // Rotation parameter s in [0, 1] at time t (ns) and the position index.
  void at(double t, std::size_t& p, double& s) const {
    const double cycle = toSeconds(dwell_ + rot_);
    p = std::min(static_cast<std::size_t>(std::max(0.0, t) / cycle), q_.size() - 1);
    const double tau = (t - static_cast<double>(p) * cycle - toSeconds(dwell_)) / toSeconds(rot_);
    s = (p + 1 < q_.size() && tau > 0.0) ? smooth(std::min(tau, 1.0)) : 0.0;
  }
  Quaterniond attitude(double t) const {
    std::size_t p;
    double s;
    at(t, p, s);
    return s > 0.0 ? q_[p] * nav::quatFromRotationVector(s * phi_[p]) : q_[p];
  }
  // Exact angle increment of the body w.r.t. the level frame over (t0, t1] (fixed axis).
  Vector3d angleIncrement(double t0, double t1) const {
    std::size_t p0, p1;
    double s0, s1;
    at(t0, p0, s0);
    at(t1, p1, s1);
    if (p1 != p0) s1 = 1.0;  // interval ends exactly at a segment boundary
    return p0 + 1 < q_.size() ? Vector3d((s1 - s0) * phi_[p0]) : Vector3d::Zero();
  }

 private:
  std::vector<Quaterniond> q_;
  std::vector<Vector3d> phi_;
  Timestamp dwell_, rot_;
};

nav::ImuArrayCalibration withBiases(nav::ImuArrayCalibration c, const std::vector<Vector3d>& da,
                                    const std::vector<Vector3d>& dg) {
  for (std::size_t j = 0; j < c.imus.size(); ++j) {
    c.imus[j].accel.bias += da[j];
    c.imus[j].gyro.bias += dg[j];
  }
  return c;
}

}  // namespace

SimulatedSession simulateSession(const SessionSimConfig& cfg) {
  const int imus = cfg.imu_count > 0 ? cfg.imu_count : static_cast<int>(cfg.calibration.imus.size());
  if (imus < 1 || imus > static_cast<int>(cfg.calibration.imus.size())) {
    throw std::invalid_argument("imu_count must be between 1 and the IMUs of the calibration file");
  }
  if (!(cfg.imu_rate > 0.0) || !(cfg.dwell > 0.0) || !(cfg.rotation_time > 0.0)) {
    throw std::invalid_argument("imu rate, dwell and rotation time must be positive");
  }
  const Timestamp period = fromSeconds(1.0 / cfg.imu_rate);
  const Timestamp dwell = std::max<Timestamp>(1, std::llround(cfg.dwell * cfg.imu_rate)) * period;
  const Timestamp rot = std::max<Timestamp>(1, std::llround(cfg.rotation_time * cfg.imu_rate)) * period;

  const std::vector<Vector3d> up = tour(cfg.custom_normals.empty() ? faceNormals(cfg.solid) : cfg.custom_normals);
  GaussianRng twist_rng(cfg.seed ^ 0x5eed5eedULL);
  const Vector3d z = Vector3d::UnitZ();
  std::vector<Quaterniond> q{Quaterniond(Eigen::AngleAxisd((2.0 * twist_rng.uniform() - 1.0) * M_PI, z)) *
                             Quaterniond::FromTwoVectors(up[0], z)};
  std::vector<Vector3d> phi;
  for (std::size_t p = 0; p + 1 < up.size(); ++p) {
    const double twist = (2.0 * twist_rng.uniform() - 1.0) * cfg.max_twist;
    const Quaterniond d = Quaterniond(Eigen::AngleAxisd(twist, up[p])) * Quaterniond::FromTwoVectors(up[p + 1], up[p]);
    phi.push_back(nav::rotationVectorFromQuat(d));
    q.push_back((q.back() * d).normalized());
  }
  const SessionMotion motion(q, phi, dwell, rot);

  SimulatedSession out;
  out.truth = cfg.calibration;
  out.truth.imus.resize(imus);
  out.truth.names.resize(imus);
  CalibrationSession& s = out.session;
  s.solid = cfg.custom_normals.empty() ? solidName(cfg.solid) : "custom";
  s.imu_rate_hz = cfg.imu_rate;
  s.gravity = nav::normalGravity(cfg.latitude, cfg.height);
  s.has_latitude = true;
  s.latitude = cfg.latitude;
  s.accel_range = cfg.noise.accel.range;
  s.gyro_range = cfg.noise.gyro.range;
  s.normal_std = 1e-6;  // the simulated fixture is exact
  s.reference_imu = out.truth.reference_imu;
  s.imu_names = out.truth.names;
  const Timestamp cycle = dwell + rot;
  for (std::size_t p = 0; p < up.size(); ++p) {
    const Timestamp t0 = static_cast<Timestamp>(p) * cycle;
    s.segments.push_back({SegmentKind::kStatic, t0, t0 + dwell, static_cast<int>(p), true, up[p]});
    if (p + 1 < up.size()) s.segments.push_back({SegmentKind::kRotation, t0 + dwell, t0 + cycle, -1, false, Eigen::Vector3d::Zero()});
  }

  // Error-free interval means: gyro exact, accel and earth rate by Simpson (4 panels).
  const Vector3d w_ie_n = nav::earthRateEnu(cfg.latitude);
  const Vector3d f_n(0.0, 0.0, s.gravity);
  const std::size_t count = static_cast<std::size_t>(motion.duration() / period);
  std::vector<nav::ImuMeasurement> truth(count);
  std::vector<char> is_static(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double t1 = toSeconds(static_cast<Timestamp>(k + 1) * period), dt = toSeconds(period), t0 = t1 - dt;
    Vector3d f = Vector3d::Zero(), w = Vector3d::Zero();
    for (int i = 0; i <= 4; ++i) {
      const double c = (i == 0 || i == 4) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const Quaterniond qbn = motion.attitude(t0 + dt * i / 4.0).conjugate();
      f += c * (qbn * f_n);
      w += c * (qbn * w_ie_n);
    }
    truth[k].t = static_cast<Timestamp>(k + 1) * period;
    truth[k].accel = f / 12.0;
    truth[k].gyro = w / 12.0 + motion.angleIncrement(t0, t1) / dt;
    is_static[k] = (truth[k].t % cycle) <= dwell && (truth[k].t % cycle) > 0;
  }

  std::vector<Vector3d> mean_a(imus, Vector3d::Zero()), mean_g(imus, Vector3d::Zero());
  s.imu.resize(imus);
  for (int j = 0; j < imus; ++j) {
    nav::TriadNoiseProcess gyro(cfg.noise.gyro), accel(cfg.noise.accel);
    GaussianRng rng(cfg.seed * 1000003ULL + static_cast<std::uint64_t>(j));
    double n_static = 0.0;
    s.imu[j].reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      nav::ImuMeasurement m = nav::applyDeterministicErrors(truth[k], out.truth.imus[j]);
      m.imu_index = j;
      m.gyro = gyro.apply(m.gyro, toSeconds(period), rng);
      m.accel = accel.apply(m.accel, toSeconds(period), rng);
      if (is_static[k]) {
        mean_a[j] += accel.markovBias() + accel.randomWalkBias();
        mean_g[j] += gyro.markovBias() + gyro.randomWalkBias();
        n_static += 1.0;
      }
      s.imu[j].push_back(m);
    }
    mean_a[j] /= n_static;
    mean_g[j] /= n_static;
  }
  out.effective = withBiases(out.truth, mean_a, mean_g);
  return out;
}

}  // namespace imanav::calibration
