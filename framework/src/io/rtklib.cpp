#include "imanav/io/rtklib.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/text_table.hpp"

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

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr const char* kSupportedHint =
    "supported: RTKPOST/RNX2RTKP output with 'Solution Format: Lat/Lon/Height', 'Latitude/Longitude "
    "Format: ddd.ddddddd', time system GPST, blank field separator, header on";

std::vector<std::string_view> commentTokens(std::string_view text) {
  const auto percent = text.find('%');
  std::vector<std::string_view> tokens;
  splitFields(text.substr(percent + 1), Delimiter::Whitespace, tokens);
  return tokens;
}

bool isTimeLabel(std::string_view token) { return token == "GPST" || token == "UTC" || token == "JST"; }

RtklibPosColumns columnsFromHeader(const LineReader& lines, const std::vector<std::string_view>& tokens) {
  const std::string& file = lines.fileName();
  const std::size_t line = lines.number();
  auto has = [&](std::string_view name) { return std::find(tokens.begin(), tokens.end(), name) != tokens.end(); };
  if (tokens[0] != "GPST") {
    throw DataError(file, line, 0, "time system " + std::string(tokens[0]) + " is not supported",
                    "write the solution in GPST (RTKPOST: Time Format 'ww ssss GPST' or 'yyyy/mm/dd hh:mm:ss GPST')");
  }
  if (has("latitude(d'\")")) {
    throw DataError(file, line, 0, "latitude/longitude in deg-min-sec are not supported", kSupportedHint);
  }
  if (has("x-ecef(m)")) throw DataError(file, line, 0, "ECEF x/y/z solutions are not supported", kSupportedHint);
  if (has("e-baseline(m)")) throw DataError(file, line, 0, "ENU baseline solutions are not supported", kSupportedHint);
  auto field = [&](std::string_view name) -> std::size_t {
    const auto found = std::find(tokens.begin(), tokens.end(), name);
    if (found == tokens.end()) {
      throw DataError(file, line, 0, "column header has no '" + std::string(name) + "' column", kSupportedHint);
    }
    return static_cast<std::size_t>(found - tokens.begin()) + 1;  // the time label spans two data fields
  };
  RtklibPosColumns columns;
  columns.field_count = tokens.size() + 1;
  columns.latitude = field("latitude(deg)");
  columns.longitude = field("longitude(deg)");
  columns.height = field("height(m)");
  columns.quality = field("Q");
  columns.sdn = field("sdn(m)");
  columns.sde = field("sde(m)");
  columns.sdu = field("sdu(m)");
  if (has("vn(m/s)")) {
    columns.vn = field("vn(m/s)");
    columns.ve = field("ve(m/s)");
    columns.vu = field("vu(m/s)");
    columns.sdvn = field("sdvn");
    columns.sdve = field("sdve");
    columns.sdvu = field("sdvu");
  }
  return columns;
}

RtklibPosColumns scanHeader(const std::filesystem::path& file) {
  LineReader lines(file, "%");
  bool any_line = false;
  while (lines.next()) {
    any_line = true;
    if (!lines.isComment()) break;
    const auto tokens = commentTokens(lines.text());
    if (tokens.size() >= 2 && isTimeLabel(tokens[0])) return columnsFromHeader(lines, tokens);
  }
  if (!any_line) throw DataError(lines.fileName(), 0, 0, "file is empty");
  throw DataError(lines.fileName(), lines.number(), 0,
                  "no RTKLIB column header line ('%  GPST  latitude(deg) longitude(deg) ...') before the first record",
                  "enable the solution header (RTKPOST option 'Output Header', outhead=on)");
}

TableLayout posLayout(const RtklibPosColumns& columns) {
  TableLayout layout;
  layout.delimiter = Delimiter::Whitespace;
  layout.has_header = false;
  layout.comment_chars = "%";
  layout.column_count = columns.field_count;
  return layout;
}

double standardDeviation(const Row& row, std::size_t i) {
  const double value = row.number(i);
  if (value < 0.0) throw row.fieldError(i, "standard deviation must not be negative");
  return value;
}

}  // namespace

RtklibPosReader::RtklibPosReader(const std::filesystem::path& file, RtklibPosOptions options)
    : options_(std::move(options)),
      columns_(scanHeader(file)),
      table_(file, posLayout(columns_), options_.validation),
      epoch_gps_(options_.epoch_gps) {}

Timestamp RtklibPosReader::absoluteTime(const Row& row) {
  if (!time_format_) {
    time_format_ = row.field(0).find('/') != std::string_view::npos ? RtklibTimeFormat::Calendar
                                                                     : RtklibTimeFormat::WeekSeconds;
  }
  if (*time_format_ == RtklibTimeFormat::Calendar) {
    const Parsed<Timestamp> t = parseCalendarGpsTime(row.field(0), row.field(1));
    if (!t.value) throw row.fieldError(0, t.problem, "this file's first record uses yyyy/mm/dd hh:mm:ss.sss");
    return *t.value;
  }
  const std::int64_t week = row.integer(0);
  if (week < 0 || week > 9999) throw row.fieldError(0, "GPS week " + std::to_string(week) + " out of range");
  const Timestamp seconds_of_week = row.time(1, kNanosPerSecond);
  if (seconds_of_week < 0 || seconds_of_week >= kNanosPerGpsWeek) {
    throw row.fieldError(1, "seconds of week outside [0, 604800)");
  }
  return gpsTimeFromWeekSeconds(week, seconds_of_week);
}

nav::GnssMeasurement RtklibPosReader::decode(const Row& row) {
  const Timestamp absolute = absoluteTime(row);
  nav::GnssMeasurement g;
  const double latitude_deg = row.number(columns_.latitude);
  if (std::abs(latitude_deg) > 90.0) throw row.fieldError(columns_.latitude, "latitude outside [-90, 90] deg");
  g.llh = Eigen::Vector3d(latitude_deg * kRadPerDeg, row.number(columns_.longitude) * kRadPerDeg,
                          row.number(columns_.height));
  g.pos_std_enu = Eigen::Vector3d(standardDeviation(row, columns_.sde), standardDeviation(row, columns_.sdn),
                                  standardDeviation(row, columns_.sdu));
  const std::int64_t quality = row.integer(columns_.quality);
  g.valid = std::find(options_.valid_quality.begin(), options_.valid_quality.end(), quality) !=
            options_.valid_quality.end();
  g.has_velocity = hasVelocity();
  if (g.has_velocity) {
    g.vel_enu = Eigen::Vector3d(row.number(*columns_.ve), row.number(*columns_.vn), row.number(*columns_.vu));
    g.vel_std_enu = Eigen::Vector3d(standardDeviation(row, *columns_.sdve), standardDeviation(row, *columns_.sdvn),
                                    standardDeviation(row, *columns_.sdvu));
  }
  if (!epoch_gps_) epoch_gps_ = absolute;
  g.t = absolute - *epoch_gps_;
  return g;
}

std::optional<nav::GnssMeasurement> RtklibPosReader::next() {
  return nextCheckedRecord(
      table_, [this](const Row& row) { return decode(row); }, [](const nav::GnssMeasurement& g) { return g.t; });
}

std::vector<nav::GnssMeasurement> readRtklibPos(const std::filesystem::path& file, const RtklibPosOptions& options,
                                           ReadReport* report) {
  RtklibPosReader reader(file, options);
  std::vector<nav::GnssMeasurement> all;
  while (auto g = reader.next()) all.push_back(*g);
  if (report) *report = reader.report();
  return all;
}

}  // namespace imanav::io
