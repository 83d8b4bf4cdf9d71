#include "imanav/nav/io/axis_mapping.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace imanav::nav::io {

Eigen::Matrix3d axisMappingFromNames(const std::array<std::string_view, 3>& body_axes_in_sensor_axes) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  std::array<bool, 3> used{false, false, false};
  for (int row = 0; row < 3; ++row) {
    std::string_view name = body_axes_in_sensor_axes[static_cast<std::size_t>(row)];
    double sign = 1.0;
    if (!name.empty() && (name.front() == '-' || name.front() == '+')) {
      sign = name.front() == '-' ? -1.0 : 1.0;
      name.remove_prefix(1);
    }
    int column = -1;
    if (name == "x" || name == "X") column = 0;
    if (name == "y" || name == "Y") column = 1;
    if (name == "z" || name == "Z") column = 2;
    if (column < 0) {
      throw std::invalid_argument("'" + std::string(body_axes_in_sensor_axes[static_cast<std::size_t>(row)]) +
                                  "' is not an axis name (x, y, z with an optional sign)");
    }
    if (used[static_cast<std::size_t>(column)]) {
      throw std::invalid_argument("sensor axis '" + std::string(name) + "' is used twice");
    }
    used[static_cast<std::size_t>(column)] = true;
    m(row, column) = sign;
  }
  if (m.determinant() < 0.0) {
    throw std::invalid_argument("the mapping mirrors the frame (determinant -1); flip the sign of one axis");
  }
  return m;
}

std::string rotationMatrixProblem(const Eigen::Matrix3d& m) {
  if (!m.allFinite()) return "the matrix has non-finite entries";
  if (!(m.transpose() * m).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) return "the matrix is not orthonormal";
  if (m.determinant() < 0.0) return "the matrix mirrors the frame (determinant -1)";
  return {};
}

}  // namespace imanav::nav::io
