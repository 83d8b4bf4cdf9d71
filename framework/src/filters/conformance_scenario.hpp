#pragma once
// The nonlinear benchmark of the consistency and determinism checks: a
// constant-velocity target tracked by range and bearing from the origin.
#include <cstdint>
#include <type_traits>

#include "imanav/filters/filter.hpp"

namespace imanav::filters::conformance {

struct RangeBearingScenario {
  double dt = 1.0;
  double q = 0.01;              // white-acceleration spectral density, m^2/s^3
  double sigma_range = 2.0;     // m
  double sigma_bearing = 0.01;  // rad
  double sigma_pos0 = 10.0;     // m, initial position uncertainty
  double sigma_vel0 = 1.0;      // m/s, initial velocity uncertainty

  // One seeded run of `steps` predict/update cycles. After each update calls
  // observe(step, truth). Returns the first error status, if any.
  template <class Observer>
  FilterStatus run(Filter& f, std::uint64_t seed, int steps, Observer&& observe) const;

  FilterStatus runImpl(Filter& f, std::uint64_t seed, int steps,
                       void (*observe)(void*, int, const StateVector&), void* ctx) const;
};

template <class Observer>
FilterStatus RangeBearingScenario::run(Filter& f, std::uint64_t seed, int steps,
                                       Observer&& observe) const {
  return runImpl(
      f, seed, steps,
      [](void* ctx, int k, const StateVector& truth) { (*static_cast<std::remove_reference_t<Observer>*>(ctx))(k, truth); },
      &observe);
}

}  // namespace imanav::filters::conformance
