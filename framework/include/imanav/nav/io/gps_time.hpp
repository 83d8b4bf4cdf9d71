#pragma once
// Absolute GPS time as int64 nanoseconds since the GPS epoch
// 1980-01-06 00:00:00 GPST (no leap seconds: GPST is continuous).
#include <cstdint>
#include <string_view>

#include "imanav/nav/io/fields.hpp"
#include "imanav/time.hpp"

namespace imanav::nav::io {

inline constexpr Timestamp kNanosPerGpsWeek = Timestamp{604800} * kNanosPerSecond;

Timestamp gpsTimeFromWeekSeconds(std::int64_t week, Timestamp nanos_of_week);

// Calendar date and time of day in GPST; seconds_nanos is the seconds of the
// minute in ns. Empty value (with the reason) for an impossible date or time.
Parsed<Timestamp> gpsTimeFromCalendar(int year, int month, int day, int hour, int minute, Timestamp seconds_nanos);

// "2020/01/01" and "00:00:00.000" (also '-' as date separator), exact to 1 ns.
Parsed<Timestamp> parseCalendarGpsTime(std::string_view date, std::string_view time_of_day);

}  // namespace imanav::nav::io
