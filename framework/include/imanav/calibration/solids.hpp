#pragma once
// Platonic solids of the multi-position calibration fixture: outward face
// normals in the fixture (= array body) frame, unit length.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace imanav::calibration {

enum class Solid { kCube, kOctahedron, kDodecahedron, kIcosahedron };

// Throws std::invalid_argument for an unknown name.
Solid parseSolid(const std::string& name);
const char* solidName(Solid s);

// 6, 8, 12 or 20 unit normals.
std::vector<Eigen::Vector3d> faceNormals(Solid s);

}  // namespace imanav::calibration
