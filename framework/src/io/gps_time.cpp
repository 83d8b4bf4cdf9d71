#include "imanav/io/gps_time.hpp"

#include <charconv>
#include <string>

namespace imanav::io {
namespace {

std::int64_t daysFromCivil(std::int64_t year, int month, int day) {
  year -= month <= 2 ? 1 : 0;
  const std::int64_t era = (year >= 0 ? year : year - 399) / 400;
  const std::int64_t year_of_era = year - era * 400;
  const std::int64_t day_of_year = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const std::int64_t day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + day_of_era - 719468;
}

// Inverse of daysFromCivil (days since 1970-01-01 -> proleptic Gregorian date).
void civilFromDays(std::int64_t days, int& year, int& month, int& day) {
  days += 719468;
  const std::int64_t era = (days >= 0 ? days : days - 146096) / 146097;
  const std::int64_t day_of_era = days - era * 146097;
  const std::int64_t year_of_era = (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const std::int64_t day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const std::int64_t mp = (5 * day_of_year + 2) / 153;
  day = static_cast<int>(day_of_year - (153 * mp + 2) / 5 + 1);
  month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  year = static_cast<int>(year_of_era + era * 400 + (month <= 2 ? 1 : 0));
}

int daysInMonth(int year, int month) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
  return month == 2 && leap ? 29 : kDays[month - 1];
}

bool parseFixedInt(std::string_view text, int& value) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

// Splits "a?b?c" at both separators (either of seps), exactly three parts.
bool splitThree(std::string_view text, std::string_view seps, std::string_view (&parts)[3]) {
  const auto first = text.find_first_of(seps);
  if (first == std::string_view::npos) return false;
  const auto second = text.find_first_of(seps, first + 1);
  if (second == std::string_view::npos || text.find_first_of(seps, second + 1) != std::string_view::npos) return false;
  parts[0] = text.substr(0, first);
  parts[1] = text.substr(first + 1, second - first - 1);
  parts[2] = text.substr(second + 1);
  return true;
}

Parsed<Timestamp> notA(std::string_view text, std::string_view what) {
  std::string problem = "'";
  problem.append(text).append("' is not ").append(what);
  return {std::nullopt, problem};
}

const std::int64_t kGpsEpochDays = daysFromCivil(1980, 1, 6);

}  // namespace

Timestamp gpsTimeFromWeekSeconds(std::int64_t week, Timestamp nanos_of_week) {
  return week * kNanosPerGpsWeek + nanos_of_week;
}

Parsed<Timestamp> gpsTimeFromCalendar(int year, int month, int day, int hour, int minute, Timestamp seconds_nanos) {
  if (year < 1980 || year > 2200) return {std::nullopt, "year " + std::to_string(year) + " outside 1980..2200"};
  if (month < 1 || month > 12) return {std::nullopt, "month " + std::to_string(month) + " outside 1..12"};
  if (day < 1 || day > daysInMonth(year, month)) return {std::nullopt, "day " + std::to_string(day) + " does not exist"};
  if (hour < 0 || hour > 23 || minute < 0 || minute > 59) return {std::nullopt, "time of day out of range"};
  if (seconds_nanos < 0 || seconds_nanos >= 60 * kNanosPerSecond) return {std::nullopt, "seconds outside [0, 60)"};
  const std::int64_t days = daysFromCivil(year, month, day) - kGpsEpochDays;
  if (days < 0) return {std::nullopt, "date before the GPS epoch 1980/01/06"};
  const std::int64_t minutes = (days * 24 + hour) * 60 + minute;
  return {minutes * 60 * kNanosPerSecond + seconds_nanos, {}};
}

Parsed<Timestamp> parseCalendarGpsTime(std::string_view date, std::string_view time_of_day) {
  std::string_view date_parts[3];
  std::string_view time_parts[3];
  int year = 0, month = 0, day = 0, hour = 0, minute = 0;
  if (!splitThree(date, "/-", date_parts) || !parseFixedInt(date_parts[0], year) ||
      !parseFixedInt(date_parts[1], month) || !parseFixedInt(date_parts[2], day)) {
    return notA(date, "a date yyyy/mm/dd");
  }
  if (!splitThree(time_of_day, ":", time_parts) || !parseFixedInt(time_parts[0], hour) ||
      !parseFixedInt(time_parts[1], minute)) {
    return notA(time_of_day, "a time hh:mm:ss.sss");
  }
  const Parsed<Timestamp> seconds = parseDecimalNanos(time_parts[2], kNanosPerSecond);
  if (!seconds.value || time_parts[2].empty() || time_parts[2].front() == '-' || time_parts[2].front() == '+') {
    return notA(time_of_day, "a time hh:mm:ss.sss");
  }
  return gpsTimeFromCalendar(year, month, day, hour, minute, *seconds.value);
}

GpsWeekTime gpsWeekTime(Timestamp gps_time) {
  return {gps_time / kNanosPerGpsWeek, gps_time % kNanosPerGpsWeek};
}

GpsCalendarTime gpsCalendarTime(Timestamp gps_time) {
  constexpr Timestamp kNanosPerMinute = 60 * kNanosPerSecond;
  constexpr Timestamp kNanosPerDay = 86400 * kNanosPerSecond;
  GpsCalendarTime c;
  civilFromDays(gps_time / kNanosPerDay + kGpsEpochDays, c.year, c.month, c.day);
  const Timestamp of_day = gps_time % kNanosPerDay;
  const Timestamp minutes = of_day / kNanosPerMinute;
  c.hour = static_cast<int>(minutes / 60);
  c.minute = static_cast<int>(minutes % 60);
  c.nanos_of_minute = of_day % kNanosPerMinute;
  return c;
}

}  // namespace imanav::io
