#include "imanav/nav/io/imu_units.hpp"

namespace imanav::nav::io {

std::int64_t nanosPerUnit(TimeUnit unit) {
  switch (unit) {
    case TimeUnit::Seconds: return 1'000'000'000;
    case TimeUnit::Milliseconds: return 1'000'000;
    case TimeUnit::Microseconds: return 1'000;
    case TimeUnit::Nanoseconds: return 1;
  }
  return 1'000'000'000;
}

bool isIncrement(GyroUnit unit) { return unit == GyroUnit::RadIncrement || unit == GyroUnit::DegIncrement; }

bool isIncrement(AccelUnit unit) { return unit == AccelUnit::MetersPerSecondIncrement; }

std::optional<TimeUnit> timeUnitFromName(std::string_view name) {
  if (name == "s") return TimeUnit::Seconds;
  if (name == "ms") return TimeUnit::Milliseconds;
  if (name == "us") return TimeUnit::Microseconds;
  if (name == "ns") return TimeUnit::Nanoseconds;
  return std::nullopt;
}

std::optional<GyroUnit> gyroUnitFromName(std::string_view name) {
  if (name == "rad/s") return GyroUnit::RadPerSecond;
  if (name == "deg/s") return GyroUnit::DegPerSecond;
  if (name == "rad") return GyroUnit::RadIncrement;
  if (name == "deg") return GyroUnit::DegIncrement;
  return std::nullopt;
}

std::optional<AccelUnit> accelUnitFromName(std::string_view name) {
  if (name == "m/s^2" || name == "m/s2") return AccelUnit::MetersPerSecond2;
  if (name == "g") return AccelUnit::StandardGravity;
  if (name == "m/s") return AccelUnit::MetersPerSecondIncrement;
  return std::nullopt;
}

}  // namespace imanav::nav::io
