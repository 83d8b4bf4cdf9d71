#pragma once
// RTKLIB .pos files (docs/data-formats.md, "RTKLIB .pos") and the absolute
// GPS time their records are stamped with.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "imanav/io/fields.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/io/validation.hpp"
#include "imanav/nav/types.hpp"
#include "imanav/time.hpp"

namespace imanav::io {

// Absolute GPS time as int64 nanoseconds since the GPS epoch
// 1980-01-06 00:00:00 GPST (no leap seconds: GPST is continuous).
inline constexpr Timestamp kNanosPerGpsWeek = Timestamp{604800} * kNanosPerSecond;

Timestamp gpsTimeFromWeekSeconds(std::int64_t week, Timestamp nanos_of_week);

// Calendar date and time of day in GPST; seconds_nanos is the seconds of the
// minute in ns. Empty value (with the reason) for an impossible date or time.
Parsed<Timestamp> gpsTimeFromCalendar(int year, int month, int day, int hour, int minute, Timestamp seconds_nanos);

// "2020/01/01" and "00:00:00.000" (also '-' as date separator), exact to 1 ns.
Parsed<Timestamp> parseCalendarGpsTime(std::string_view date, std::string_view time_of_day);

// Streams GNSS solutions from an RTKLIB .pos file (RTKPOST / RNX2RTKP output)
// in the lat/lon/height-in-degrees format, optionally with velocity columns.
// Supported and rejected variants: docs/data-formats.md, "RTKLIB .pos".
struct RtklibPosOptions {
  // Quality flags Q that make a fix valid (1 fix, 2 float, 3 sbas, 4 dgps,
  // 5 single, 6 ppp); other records are kept with valid = false.
  std::vector<int> valid_quality{1, 2, 3, 4, 5, 6};
  // Absolute GPS time (see gps_time.hpp) that becomes t = 0; default: the first record.
  std::optional<Timestamp> epoch_gps;
  ValidationOptions validation = ValidationOptions::forGnss();
};

enum class RtklibTimeFormat { Calendar, WeekSeconds };  // "2020/01/01 00:00:00.000" | "2086 259200.000"

// Data field positions of one .pos file, taken from its column header line.
struct RtklibPosColumns {
  std::size_t field_count = 0;
  std::size_t latitude = 0, longitude = 0, height = 0, quality = 0;
  std::size_t sdn = 0, sde = 0, sdu = 0;
  std::optional<std::size_t> vn, ve, vu, sdvn, sdve, sdvu;
};

class RtklibPosReader {
 public:
  // Reads the '%' header; throws DataError for a missing file or an
  // unsupported variant (ECEF, ENU, deg-min-sec, UTC/JST time, no column header).
  explicit RtklibPosReader(const std::filesystem::path& file, RtklibPosOptions options = {});

  std::optional<nav::GnssMeasurement> next();
  const ReadReport& report() const { return table_.report(); }

  bool hasVelocity() const { return columns_.vn.has_value(); }
  // Known once the first record is read (or when configured).
  std::optional<Timestamp> epochGps() const { return epoch_gps_; }
  std::optional<RtklibTimeFormat> timeFormat() const { return time_format_; }

 private:
  nav::GnssMeasurement decode(const Row& row);
  Timestamp absoluteTime(const Row& row);

  RtklibPosOptions options_;
  RtklibPosColumns columns_;
  TextTable table_;
  std::optional<Timestamp> epoch_gps_;
  std::optional<RtklibTimeFormat> time_format_;
};

std::vector<nav::GnssMeasurement> readRtklibPos(const std::filesystem::path& file, const RtklibPosOptions& options = {},
                                           ReadReport* report = nullptr);

}  // namespace imanav::io
