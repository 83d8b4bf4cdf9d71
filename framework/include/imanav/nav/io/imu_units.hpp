#pragma once
// Units of recorded IMU data and of time columns, with their configuration names.
#include <cstdint>
#include <optional>
#include <string_view>

namespace imanav::nav::io {

enum class TimeUnit { Seconds, Milliseconds, Microseconds, Nanoseconds };  // "s" "ms" "us" "ns"
enum class GyroUnit { RadPerSecond, DegPerSecond, RadIncrement, DegIncrement };  // "rad/s" "deg/s" "rad" "deg"
enum class AccelUnit { MetersPerSecond2, StandardGravity, MetersPerSecondIncrement };  // "m/s^2" "g" "m/s"

std::int64_t nanosPerUnit(TimeUnit unit);
bool isIncrement(GyroUnit unit);
bool isIncrement(AccelUnit unit);

std::optional<TimeUnit> timeUnitFromName(std::string_view name);
std::optional<GyroUnit> gyroUnitFromName(std::string_view name);
std::optional<AccelUnit> accelUnitFromName(std::string_view name);  // "m/s2" is also accepted

}  // namespace imanav::nav::io
