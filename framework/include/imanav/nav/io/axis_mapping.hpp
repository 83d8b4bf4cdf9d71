#pragma once
// Sensor-to-body axis mappings: body = M * sensor. Written either as three
// signed axis names (body x, y, z in terms of sensor axes), e.g. {"x", "-y", "-z"},
// or as a full 3x3 matrix. Only proper rotations are accepted: a mapping
// that mirrors the frame (determinant -1) is almost always a sign mistake.
#include <array>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace imanav::nav::io {

// Throws std::invalid_argument for an unknown name, a repeated axis or a mirror.
Eigen::Matrix3d axisMappingFromNames(const std::array<std::string_view, 3>& body_axes_in_sensor_axes);

// Empty when m is a rotation matrix (orthonormal within 1e-6, determinant +1),
// else what is wrong with it.
std::string rotationMatrixProblem(const Eigen::Matrix3d& m);

}  // namespace imanav::nav::io
