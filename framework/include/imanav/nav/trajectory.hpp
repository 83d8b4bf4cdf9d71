#pragma once
// Truth trajectory generator: TruthSample at the IMU rate from a motion
// definition (motion.hpp), with body specific force and angular rate exactly
// consistent with the earth model used by the mechanization:
//   v^n = C_b^n [0, V, 0],                      (motion.hpp)
//   w_nb^b from the Euler-angle rates of eq. (4) (C_b^n = Rz(-psi) Rx(theta) Ry(gamma)),
//   w_ib^b = w_nb^b + C_n^b (w_ie^n + w_en^n),
//   f^b    = C_n^b (dv^n/dt + (2 w_ie^n + w_en^n) x v^n - g^n).
// Speed and attitude are closed-form in time (motion_profile.hpp); the
// position is integrated with RK4 on an internal grid of <= 1 ms, and the IMU
// outputs are the exact interval means (composite Simpson on the same grid):
// gyro = (1/dt) int w_ib^b dt, accel = (1/dt) int f^b dt over (t_{k-1}, t_k],
// i.e. what an integrating IMU delivers. Sample 0 holds the instantaneous
// values at t = 0 (the vehicle is assumed to be in the initial state before).
#include <vector>

#include "imanav/nav/motion.hpp"
#include "imanav/nav/motion_profile.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav {

// Instantaneous body specific force and angular rate for a kinematic point at
// a geodetic position.
struct BodyKinematics {
  Eigen::Quaterniond q_nb;
  Eigen::Vector3d vel_enu;
  Eigen::Vector3d f_b;
  Eigen::Vector3d w_ib_b;
};
BodyKinematics bodyKinematics(const KinematicPoint& k, const Eigen::Vector3d& llh);

class TrajectoryGenerator {
 public:
  // Throws MotionError if the definition is infeasible or a segment is not a
  // whole number of IMU periods.
  explicit TrajectoryGenerator(const MotionDefinition& def);

  Timestamp period() const { return period_; }
  std::size_t sampleCount() const { return sample_count_; }  // including sample 0
  // Produces the next sample; false after the last one.
  bool next(TruthSample& out);

 private:
  MotionProfile profile_;
  Timestamp period_ = 0;
  int substeps_ = 0;  // even number of RK4/Simpson steps per IMU period
  std::size_t sample_count_ = 0;
  std::size_t index_ = 0;
  Eigen::Vector3d llh_;
};

// All samples of a definition (60001 for 600 s at 100 Hz).
std::vector<TruthSample> generateTrajectory(const MotionDefinition& def);

}  // namespace imanav::nav
