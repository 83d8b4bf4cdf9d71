#include "imanav/nodes/solution_guard.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "imanav/io/physical_bounds.hpp"

namespace imanav::nodes {
namespace {

template <class... Args>
std::string text(const char* fmt, Args... args) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace

std::string implausibility(const NavSolution& s, SolutionCheck check) {
  const bool physical = check == SolutionCheck::kPhysical;
  constexpr const char* kAxis[3] = {"east", "north", "up"};
  if (!s.q_nb.coeffs().allFinite() || !(s.q_nb.norm() > 0.5)) return "attitude quaternion not finite or not a rotation";
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(s.vel_enu(i))) return text("velocity %s %g m/s", kAxis[i], s.vel_enu(i));
    if (physical && std::abs(s.vel_enu(i)) > io::bounds::kSpeed)
      return text("velocity %s %.3g m/s beyond %.0e m/s", kAxis[i], s.vel_enu(i), io::bounds::kSpeed);
  }
  constexpr double kHalfPi = std::numbers::pi / 2;
  if (!std::isfinite(s.llh.x()) || (physical && std::abs(s.llh.x()) > kHalfPi))
    return text("latitude %.6g rad beyond +-%.4f rad", s.llh.x(), kHalfPi);
  if (!std::isfinite(s.llh.y())) return text("longitude %g rad", s.llh.y());
  if (!std::isfinite(s.llh.z()) || (physical && std::abs(s.llh.z()) > io::bounds::kHeight))
    return text("height %.3g m beyond +-%.0e m", s.llh.z(), io::bounds::kHeight);
  if (!s.covariance.allFinite()) return "covariance not finite";
  return {};
}

void requirePlausible(const NavSolution& s, std::string_view node, SolutionCheck check) {
  std::string what = implausibility(s, check);
  if (what.empty()) return;
  char at[64];
  std::snprintf(at, sizeof at, "%.3f s", toSeconds(s.header.t));
  throw std::runtime_error("node `" + std::string(node) + "` diverged at " + at + ": " + what +
                           "; the run stops, the solutions before are written. The inputs before that time are "
                           "each plausible but not consistent (a wrong GNSS fix, a mistuned filter or noise "
                           "model; docs/reliability.md)");
}

}  // namespace imanav::nodes
