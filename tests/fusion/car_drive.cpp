#include "car_drive.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "imanav/base/gaussian.hpp"
#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"
#include "imanav/nav/trajectory.hpp"

using namespace imanav;
using namespace imanav::nav;

namespace fusion_test {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDegPerHour = kDeg / 3600.0;
constexpr double kMg = 9.80665e-3;

MotionDefinition course(double static_s, double stop_s) {
  MotionDefinition d;
  d.imu_rate = 100.0;
  d.initial_llh = Eigen::Vector3d(30.5 * kDeg, 114.3 * kDeg, 25.0);
  d.initial_attitude = EulerAngles{-60.0 * kDeg, 1.5 * kDeg, -2.0 * kDeg};
  d.segments.push_back({SegmentType::kStatic, static_s});
  auto seg = [&](SegmentType type, double duration, double speed, double heading_deg) {
    MotionSegment s{type, duration};
    s.speed_change = speed;
    s.heading_change = heading_deg * kDeg;
    d.segments.push_back(s);
  };
  seg(SegmentType::kAccelerate, 10, 12, 0);
  seg(SegmentType::kCruise, 20, 0, 0);
  seg(SegmentType::kTurn, 15, 0, 90);
  seg(SegmentType::kCruise, 20, 0, 0);
  seg(SegmentType::kAccelerate, 8, 6, 0);
  seg(SegmentType::kTurn, 15, 0, -120);
  seg(SegmentType::kCruise, 25, 0, 0);
  seg(SegmentType::kAccelerate, 10, -10, 0);
  seg(SegmentType::kTurn, 20, 0, 150);
  if (stop_s > 0.0) {
    seg(SegmentType::kAccelerate, 8, -8, 0);
    d.segments.push_back({SegmentType::kStatic, stop_s});
    seg(SegmentType::kAccelerate, 8, 8, 0);
  }
  seg(SegmentType::kAccelerate, 10, 8, 0);
  seg(SegmentType::kCruise, 30, 0, 0);
  seg(SegmentType::kTurn, 15, 0, -90);
  seg(SegmentType::kCruise, 25, 0, 0);
  seg(SegmentType::kAccelerate, 8, -6, 0);
  seg(SegmentType::kTurn, 20, 0, 100);
  seg(SegmentType::kCruise, 40, 0, 0);
  seg(SegmentType::kAccelerate, 10, -10, 0);
  return d;
}

ImuNoiseModel industrialMems() {
  ImuNoiseModel m;
  m.gyro.white = 0.3 * kDeg / 60.0;  // 0.3 deg/sqrt(h)
  m.gyro.bias_instability = 10.0 * kDegPerHour;
  m.gyro.bias_correlation_time = 1800.0;
  m.accel.white = 0.1 / 60.0;  // 0.1 m/s/sqrt(h)
  m.accel.bias_instability = 0.1 * kMg;
  m.accel.bias_correlation_time = 1800.0;
  return m;
}

// The antenna's position and velocity at a truth sample.
void antenna(const TruthSample& s, const Eigen::Vector3d& lever, Eigen::Vector3d& llh, Eigen::Vector3d& vel) {
  const Eigen::Matrix3d c_bn = s.nav.q_nb.toRotationMatrix();
  llh = s.nav.llh + enuToLlhDelta(s.nav.llh, c_bn * lever);
  vel = s.nav.vel_enu + c_bn * s.w_ib_b.cross(lever);
}

// Road and engine vibration: a few sinusoids per axis, scaled by the speed up to 1 m/s.
struct Vibration {
  static constexpr int kTones = 5;
  // axis (0-2 accel R F U, 3-5 gyro), amplitude [m/s^2 | deg/s], frequency [Hz]
  static constexpr int kAxis[kTones] = {2, 0, 1, 3, 5};
  static constexpr double kAmplitude[kTones] = {0.5, 0.2, 0.15, 0.6, 0.2};
  static constexpr double kFrequency[kTones] = {12.7, 7.3, 9.1, 10.3, 5.9};
  double phase[kTones] = {};

  explicit Vibration(GaussianRng& rng) {
    for (double& p : phase) p = std::numbers::pi * rng();
  }
  void add(double t, double speed, ImuMeasurement& m) const {
    const double scale = std::min(1.0, speed / 1.0);
    for (int i = 0; i < kTones; ++i) {
      const double v = scale * kAmplitude[i] * std::sin(2.0 * std::numbers::pi * kFrequency[i] * t + phase[i]);
      if (kAxis[i] < 3) {
        m.accel(kAxis[i]) += v;
      } else {
        m.gyro(kAxis[i] - 3) += v * kDeg;
      }
    }
  }
};

// The truth of an IMU whose body frame b' is rotated by C_b'^v in the vehicle (b of the course).
void rotateToImu(std::vector<TruthSample>& truth, const EulerAngles& mounting) {
  const Eigen::Quaterniond q_vb = quatFromEuler(mounting);  // C_b'^v
  const Eigen::Matrix3d c_vb = q_vb.toRotationMatrix().transpose();  // C_v^b'
  for (TruthSample& s : truth) {
    s.nav.q_nb = (s.nav.q_nb * q_vb).normalized();
    s.w_ib_b = c_vb * s.w_ib_b;
    s.f_b = c_vb * s.f_b;
  }
}

}  // namespace

CarDrive makeCarDrive(const CarDriveOptions& o) {
  CarDrive d;
  d.truth = generateTrajectory(course(d.static_s, o.stop_s));
  if (o.stop_s > 0.0) {
    d.stop_start = d.static_s + 143.0 + 8.0;
    d.stop_end = d.stop_start + o.stop_s;
  }
  const bool rotated = o.mounting.roll != 0.0 || o.mounting.pitch != 0.0 || o.mounting.yaw != 0.0;
  if (rotated) rotateToImu(d.truth, o.mounting);
  d.noise = industrialMems();
  d.lever_arm = rotated ? Eigen::Vector3d(dcmFromEuler(o.mounting).transpose() * o.lever_arm) : o.lever_arm;
  d.errors.gyro.bias = Eigen::Vector3d(300.0, -200.0, 150.0) * kDegPerHour;
  d.errors.accel.bias = Eigen::Vector3d(5.0, -8.0, 10.0) * kMg;
  if (o.scale_errors) {
    d.errors.gyro.scale = Eigen::Vector3d::Ones() + Eigen::Vector3d(1500.0, -1000.0, 2000.0) * 1e-6;
    d.errors.accel.scale = Eigen::Vector3d::Ones() + Eigen::Vector3d(-1000.0, 1500.0, 800.0) * 1e-6;
  }
  ImuSimulator imu(d.errors, d.noise, o.seed);
  GaussianRng rng(o.seed * 7919 + 17);
  GaussianRng vibration_rng(o.seed * 104729 + 3);
  const Vibration vibration(vibration_rng);
  const double dt = 0.01;
  const Eigen::Vector3d pos_sigma(0.02, 0.02, 0.04), vel_sigma(0.02, 0.02, 0.03);
  d.imu.reserve(d.truth.size());
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    ImuMeasurement m;
    m.t = d.truth[k].nav.t;
    m.gyro = d.truth[k].w_ib_b;
    m.accel = d.truth[k].f_b;
    if (o.vibration) vibration.add(toSeconds(m.t), d.truth[k].nav.vel_enu.norm(), m);
    d.imu.push_back(k == 0 ? applyDeterministicErrors(m, d.errors) : imu.apply(m, dt));
    if (k % 25 != 0 || k + 1 >= d.truth.size()) continue;
    // The antenna 3.7 ms after epoch k, interpolated to the fix time.
    Eigen::Vector3d p0, v0, p1, v1;
    antenna(d.truth[k], d.lever_arm, p0, v0);
    antenna(d.truth[k + 1], d.lever_arm, p1, v1);
    const double a = 0.37;
    GnssMeasurement fix;
    fix.t = m.t + 3'700'000;
    Eigen::Vector3d noise_enu(rng() * pos_sigma.x(), rng() * pos_sigma.y(), rng() * pos_sigma.z());
    fix.llh = (1 - a) * p0 + a * p1 + enuToLlhDelta(p0, noise_enu);
    fix.vel_enu = (1 - a) * v0 + a * v1 +
                  Eigen::Vector3d(rng() * vel_sigma.x(), rng() * vel_sigma.y(), rng() * vel_sigma.z());
    fix.pos_std_enu = pos_sigma;
    fix.vel_std_enu = vel_sigma;
    d.gnss.push_back(fix);
  }
  return d;
}

std::vector<Window> carDriveOutages(double first, double length, double every, int count) {
  std::vector<Window> w;
  for (int i = 0; i < count; ++i) w.push_back({first + every * i, first + every * i + length});
  return w;
}

std::vector<Window> carDriveOutages() {
  std::vector<Window> w;
  for (int i = 0; i < 10; ++i) w.push_back({70.0 + 30.0 * i, 85.0 + 30.0 * i});
  return w;
}

bool inWindows(const std::vector<Window>& windows, double t) {
  for (const Window& w : windows)
    if (t >= w.start && t < w.end) return true;
  return false;
}

fusion::InitialUncertainty carDriveStartSigma() {
  fusion::InitialUncertainty sigma;
  sigma.attitude = Eigen::Vector3d(0.5, 0.5, 1.0) * kDeg;
  sigma.velocity = Eigen::Vector3d::Constant(0.05);
  sigma.position = Eigen::Vector3d::Constant(0.05);
  return sigma;
}

}  // namespace fusion_test
