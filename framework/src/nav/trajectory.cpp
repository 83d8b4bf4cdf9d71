#include "imanav/nav/trajectory.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include "imanav/nav/attitude.hpp"
#include "imanav/nav/earth.hpp"

namespace imanav::nav {

namespace {

// The kinematics of a point at a geodetic position, C_b^n and the Euler
// angles' sines and cosines already computed, with the rate of the geodetic
// position (llhRate at the same point: the RK4 step's first slope).
struct BodyState {
  Eigen::Vector3d vel_enu;
  Eigen::Vector3d f_b;
  Eigen::Vector3d w_ib_b;
  Eigen::Vector3d llh_rate;
};

BodyState bodyState(const KinematicPoint& k, const EulerTrig& trig, const Eigen::Matrix3d& c_bn,
                    const Eigen::Vector3d& llh) {
  const double sp = trig.sin_pitch, cp = trig.cos_pitch;
  const double sr = trig.sin_roll, cr = trig.cos_roll;
  // w_nb^b = Ry(g)^T (Rx(t)^T (-psi_dot e_z) + theta_dot e_x) + gamma_dot e_y.
  const Eigen::Vector3d a(k.euler_rate.pitch, -k.euler_rate.yaw * sp, -k.euler_rate.yaw * cp);  // in pitch axes
  const Eigen::Vector3d w_nb_b(cr * a.x() - sr * a.z(), a.y() + k.euler_rate.roll, sr * a.x() + cr * a.z());
  const Eigen::Vector3d v_b(0.0, k.speed, 0.0);
  BodyState out;
  out.vel_enu = c_bn * v_b;
  const Eigen::Vector3d v_dot_n = c_bn * (w_nb_b.cross(v_b) + Eigen::Vector3d(0.0, k.speed_rate, 0.0));
  const EarthTerms earth(llh);
  const Eigen::Vector3d w_ie = earth.earthRate();
  const Eigen::Vector3d w_en = earth.transportRate(out.vel_enu);
  const Eigen::Vector3d f_n = v_dot_n + (2.0 * w_ie + w_en).cross(out.vel_enu) - earth.gravity();
  out.f_b = c_bn.transpose() * f_n;
  out.w_ib_b = w_nb_b + c_bn.transpose() * (w_ie + w_en);
  out.llh_rate = earth.llhRate(out.vel_enu);
  return out;
}

// BodyState::vel_enu alone (same operations, same values): the RK4
// position steps need only the velocity.
Eigen::Vector3d bodyVelocity(const KinematicPoint& k, const Eigen::Matrix3d& c_bn) {
  const Eigen::Vector3d v_b(0.0, k.speed, 0.0);
  return c_bn * v_b;
}

// C_b^n and the Euler angles' sines and cosines of the last angles asked
// for, recomputed only when the angles change: in the constant-attitude
// parts of a flight (cruise, climb, straight acceleration) consecutive
// points share them. The same values as computing them every time.
class AttitudeMemo {
 public:
  struct Attitude {
    EulerTrig trig;
    Eigen::Matrix3d c_bn;
  };
  const Attitude& at(const EulerAngles& e) {
    if (!valid_ || !same(e.yaw, euler_.yaw) || !same(e.pitch, euler_.pitch) || !same(e.roll, euler_.roll)) {
      euler_ = e;
      last_.trig = EulerTrig(e);
      last_.c_bn = dcmFromEuler(last_.trig);
      valid_ = true;
    }
    return last_;
  }

 private:
  // Bit for bit (-0 and +0 have sines of different signs).
  static bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

  bool valid_ = false;
  EulerAngles euler_;
  Attitude last_{EulerTrig(EulerAngles{}), Eigen::Matrix3d::Identity()};
};

}  // namespace

BodyKinematics bodyKinematics(const KinematicPoint& k, const Eigen::Vector3d& llh) {
  const EulerTrig trig(k.euler);
  const Eigen::Matrix3d c_bn = dcmFromEuler(trig);
  const BodyState b = bodyState(k, trig, c_bn, llh);
  return {Eigen::Quaterniond(c_bn).normalized(), b.vel_enu, b.f_b, b.w_ib_b};
}

TrajectoryGenerator::TrajectoryGenerator(const MotionDefinition& def)
    : profile_(def), llh_(def.initial_llh) {
  if (!(def.imu_rate > 0.0)) throw MotionError(-1, "imu_rate must be positive");
  period_ = static_cast<Timestamp>(std::llround(1e9 / def.imu_rate));
  if (std::abs(toSeconds(period_) * def.imu_rate - 1.0) > 1e-12) {
    throw MotionError(-1, "imu_rate must give a whole number of nanoseconds per period");
  }
  Timestamp total = 0;
  for (std::size_t i = 0; i < def.segments.size(); ++i) {
    const Timestamp d = fromSeconds(def.segments[i].duration);
    if (d % period_ != 0 || std::abs(toSeconds(d) - def.segments[i].duration) > 1e-9) {
      throw MotionError(static_cast<int>(i), "segment " + std::to_string(i) +
                                                 ": duration is not a whole number of IMU periods");
    }
    total += d;
  }
  sample_count_ = static_cast<std::size_t>(total / period_) + 1;
  const double dt = toSeconds(period_);
  substeps_ = 2 * static_cast<int>(std::ceil(dt / 2e-3 - 1e-9));
  if (substeps_ < 2) substeps_ = 2;
}

bool TrajectoryGenerator::next(TruthSample& out) {
  if (index_ >= sample_count_) return false;
  const Timestamp t_ns = static_cast<Timestamp>(index_) * period_;
  if (index_ == 0) {
    const BodyKinematics b = bodyKinematics(profile_.at(0.0), llh_);
    out.f_b = b.f_b;
    out.w_ib_b = b.w_ib_b;
    out.f_b_instant = b.f_b;
    out.w_ib_b_instant = b.w_ib_b;
    out.nav.t = 0;
    out.nav.q_nb = b.q_nb;
    out.nav.vel_enu = b.vel_enu;
    out.nav.llh = llh_;
    ++index_;
    return true;
  }
  const double t0 = toSeconds(t_ns - period_);
  const double dt = toSeconds(period_);
  const double h = dt / substeps_;
  Eigen::Vector3d sum_w = Eigen::Vector3d::Zero(), sum_f = Eigen::Vector3d::Zero();
  const KinematicPoint k_start = profile_.at(t0);
  AttitudeMemo attitude;
  const AttitudeMemo::Attitude& start = attitude.at(k_start.euler);
  Eigen::Matrix3d c_bn = start.c_bn;
  BodyState b = bodyState(k_start, start.trig, c_bn, llh_);
  for (int j = 0; j <= substeps_; ++j) {
    const double t = t0 + j * h;
    // Simpson weights 1 4 2 4 ... 4 1.
    const double weight = (j == 0 || j == substeps_) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
    sum_w += weight * b.w_ib_b;
    sum_f += weight * b.f_b;
    if (j == substeps_) break;
    // RK4 step of the geodetic position over [t, t + h] (velocity is closed-form in t).
    // The end point's kinematics and attitude serve both v4 and the next b.
    const KinematicPoint k_mid = profile_.at(t + 0.5 * h), k_end = profile_.at(t + h);
    const Eigen::Vector3d v2 = bodyVelocity(k_mid, attitude.at(k_mid.euler).c_bn);
    const AttitudeMemo::Attitude end = attitude.at(k_end.euler);
    const EulerTrig& trig_end = end.trig;
    const Eigen::Matrix3d& c_end = end.c_bn;
    const Eigen::Vector3d v4 = bodyVelocity(k_end, c_end);
    const Eigen::Vector3d k1 = b.llh_rate;
    const Eigen::Vector3d k2 = llhRate(llh_ + 0.5 * h * k1, v2);
    const Eigen::Vector3d k3 = llhRate(llh_ + 0.5 * h * k2, v2);
    const Eigen::Vector3d k4 = llhRate(llh_ + h * k3, v4);
    llh_ += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    b = bodyState(k_end, trig_end, c_end, llh_);
    c_bn = c_end;
  }
  out.w_ib_b = sum_w * (h / 3.0) / dt;
  out.f_b = sum_f * (h / 3.0) / dt;
  out.w_ib_b_instant = b.w_ib_b;
  out.f_b_instant = b.f_b;
  out.nav.t = t_ns;
  out.nav.q_nb = Eigen::Quaterniond(c_bn).normalized();
  out.nav.vel_enu = b.vel_enu;
  out.nav.llh = llh_;
  ++index_;
  return true;
}

std::vector<TruthSample> generateTrajectory(const MotionDefinition& def) {
  TrajectoryGenerator gen(def);
  std::vector<TruthSample> out(gen.sampleCount());
  for (auto& s : out) gen.next(s);
  return out;
}

}  // namespace imanav::nav
