#include "imanav/io/rtklib.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/physical_bounds.hpp"
#include "imanav/io/text_table.hpp"

namespace imanav::io {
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
  const double value = row.numberWithin(i, bounds::kSigma, "standard deviation", "m or m/s");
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
                          row.numberWithin(columns_.height, bounds::kHeight, "height", "m"));
  g.pos_std_enu = Eigen::Vector3d(standardDeviation(row, columns_.sde), standardDeviation(row, columns_.sdn),
                                  standardDeviation(row, columns_.sdu));
  const std::int64_t quality = row.integer(columns_.quality);
  g.valid = std::find(options_.valid_quality.begin(), options_.valid_quality.end(), quality) !=
            options_.valid_quality.end();
  g.has_velocity = hasVelocity();
  if (g.has_velocity) {
    g.vel_enu = Eigen::Vector3d(row.numberWithin(*columns_.ve, bounds::kSpeed, "velocity", "m/s"),
                                row.numberWithin(*columns_.vn, bounds::kSpeed, "velocity", "m/s"),
                                row.numberWithin(*columns_.vu, bounds::kSpeed, "velocity", "m/s"));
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
