#pragma once
// Node SDK: the last check before a fused solution leaves its node. A
// solution beyond what a vehicle on Earth reaches (io/physical_bounds.hpp:
// speed per axis 1e4 m/s, |height| 1e6 m, latitude within +-90 deg) or with
// a non-finite number means the estimator has diverged, on inputs that were
// each plausible (a wrong GNSS fix the gate let through, a mistuned filter).
// Writing it on would be silent garbage: the node stops the run instead,
// with an error that names the node, the time and the value; what was
// written before stays written (docs/reliability.md).
#include <string>
#include <string_view>

#include "imanav/runtime/messages.hpp"

namespace imanav::nodes {

// How much a solution must satisfy: kPhysical for an aided estimator (the
// bounds above), kFinite for what may legitimately drift far (a free
// mechanization's solution, written by nav_writer).
enum class SolutionCheck { kFinite, kPhysical };

// Empty when the solution passes; else what does not, e.g. "velocity north
// 1.3e+04 m/s beyond 1e+04 m/s". Allocates only when it does not pass.
std::string implausibility(const NavSolution& s, SolutionCheck check = SolutionCheck::kPhysical);

// Throws std::runtime_error "node `ins` diverged at 12.340 s: <what>; ..."
// when implausibility(s, check) is not empty. Fusion nodes check what they
// emit (kPhysical), nav_writer what it writes (kFinite).
void requirePlausible(const NavSolution& s, std::string_view node, SolutionCheck check = SolutionCheck::kPhysical);

}  // namespace imanav::nodes
