#pragma once
// Time in imanav: signed 64-bit nanoseconds since the start of a dataset (or
// any fixed epoch). Integer time keeps epochs of different sensors exactly
// comparable (a 1 Hz GNSS fix and the 100th IMU sample share one timestamp).
#include <cmath>
#include <cstdint>

namespace imanav {

using Timestamp = std::int64_t;  // nanoseconds

inline constexpr Timestamp kNanosPerSecond = 1'000'000'000;

constexpr double toSeconds(Timestamp t) { return static_cast<double>(t) * 1e-9; }

inline Timestamp fromSeconds(double s) { return static_cast<Timestamp>(std::llround(s * 1e9)); }

}  // namespace imanav
