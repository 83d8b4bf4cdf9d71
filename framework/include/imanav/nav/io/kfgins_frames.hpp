#pragma once
// Frame conventions of KF-GINS (i2Nav) versus imanav.
//   KF-GINS body frame: x forward, y right, z down (FRD); navigation frame NED.
//   imanav body frame:  x right, y forward, z up (RFU);   navigation frame ENU.
#include <Eigen/Core>

namespace imanav::nav::io {

// C_frd^rfu: v_rfu = M * v_frd, i.e. (right, forward, up) = (y_frd, x_frd, -z_frd).
// A proper rotation (180 deg about the axis (1, 1, 0)/sqrt(2)).
Eigen::Matrix3d kfginsFrdToRfu();

// (north, east, down) -> (east, north, up); also maps NED standard deviations
// when applied to their absolute values.
Eigen::Vector3d nedToEnu(const Eigen::Vector3d& ned);

}  // namespace imanav::nav::io
