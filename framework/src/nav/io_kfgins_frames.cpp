#include "imanav/nav/io/kfgins_frames.hpp"

namespace imanav::nav::io {

Eigen::Matrix3d kfginsFrdToRfu() {
  Eigen::Matrix3d m;
  m << 0.0, 1.0, 0.0,  //
      1.0, 0.0, 0.0,   //
      0.0, 0.0, -1.0;
  return m;
}

Eigen::Vector3d nedToEnu(const Eigen::Vector3d& ned) { return {ned.y(), ned.x(), -ned.z()}; }

}  // namespace imanav::nav::io
