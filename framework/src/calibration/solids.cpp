#include "imanav/calibration/solids.hpp"

#include <cmath>
#include <stdexcept>

namespace imanav::calibration {
namespace {

using Eigen::Vector3d;

// All sign combinations of the non-zero entries of v, normalised.
void addSigned(std::vector<Vector3d>& out, const Vector3d& v) {
  for (int sx : {1, -1}) {
    for (int sy : {1, -1}) {
      for (int sz : {1, -1}) {
        const Vector3d s(v.x() * sx, v.y() * sy, v.z() * sz);
        bool duplicate = false;
        for (const Vector3d& o : out) duplicate = duplicate || (o - s.normalized()).norm() < 1e-12;
        if (!duplicate) out.push_back(s.normalized());
      }
    }
  }
}

// Cyclic permutations (x, y, z), (y, z, x), (z, x, y) with all signs.
void addCyclic(std::vector<Vector3d>& out, const Vector3d& v) {
  addSigned(out, v);
  addSigned(out, Vector3d(v.y(), v.z(), v.x()));
  addSigned(out, Vector3d(v.z(), v.x(), v.y()));
}

}  // namespace

Solid parseSolid(const std::string& name) {
  if (name == "cube") return Solid::kCube;
  if (name == "octahedron") return Solid::kOctahedron;
  if (name == "dodecahedron") return Solid::kDodecahedron;
  if (name == "icosahedron") return Solid::kIcosahedron;
  throw std::invalid_argument("unknown solid '" + name + "' (expected cube, octahedron, dodecahedron, icosahedron)");
}

const char* solidName(Solid s) {
  switch (s) {
    case Solid::kCube: return "cube";
    case Solid::kOctahedron: return "octahedron";
    case Solid::kDodecahedron: return "dodecahedron";
    case Solid::kIcosahedron: return "icosahedron";
  }
  return "?";
}

std::vector<Vector3d> faceNormals(Solid s) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vector3d> n;
  switch (s) {
    case Solid::kCube: addCyclic(n, Vector3d(1, 0, 0)); break;
    case Solid::kOctahedron: addSigned(n, Vector3d(1, 1, 1)); break;
    // Dodecahedron faces point at the icosahedron vertices and vice versa.
    case Solid::kDodecahedron: addCyclic(n, Vector3d(0, 1, phi)); break;
    case Solid::kIcosahedron:
      addSigned(n, Vector3d(1, 1, 1));
      addCyclic(n, Vector3d(0, 1 / phi, phi));
      break;
  }
  return n;
}

}  // namespace imanav::calibration
