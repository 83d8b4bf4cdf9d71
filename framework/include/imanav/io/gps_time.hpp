#pragma once
// Absolute GPS time: int64 nanoseconds since the GPS epoch 1980-01-06
// 00:00:00 GPST (no leap seconds: GPST is continuous), its GPS week and
// seconds of week, and its calendar date in GPST. RTKLIB and KF-GINS files
// are stamped with it (docs/data-formats.md).
#include <cstdint>
#include <string_view>

#include "imanav/io/fields.hpp"
#include "imanav/time.hpp"

namespace imanav::io {

inline constexpr Timestamp kNanosPerGpsWeek = Timestamp{604800} * kNanosPerSecond;

Timestamp gpsTimeFromWeekSeconds(std::int64_t week, Timestamp nanos_of_week);

// Calendar date and time of day in GPST; seconds_nanos is the seconds of the
// minute in ns. Empty value (with the reason) for an impossible date or time.
Parsed<Timestamp> gpsTimeFromCalendar(int year, int month, int day, int hour, int minute, Timestamp seconds_nanos);

// "2020/01/01" and "00:00:00.000" (also '-' as date separator), exact to 1 ns.
Parsed<Timestamp> parseCalendarGpsTime(std::string_view date, std::string_view time_of_day);

// GPS week and nanoseconds of week of an absolute GPS time >= 0.
struct GpsWeekTime {
  std::int64_t week = 0;
  Timestamp nanos_of_week = 0;  // [0, kNanosPerGpsWeek)
};
GpsWeekTime gpsWeekTime(Timestamp gps_time);

// Calendar date and time of day (GPST) of an absolute GPS time >= 0.
struct GpsCalendarTime {
  int year = 1980, month = 1, day = 6, hour = 0, minute = 0;
  Timestamp nanos_of_minute = 0;  // [0, 60 s)
};
GpsCalendarTime gpsCalendarTime(Timestamp gps_time);

}  // namespace imanav::io
