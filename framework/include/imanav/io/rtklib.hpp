#pragma once
// RTKLIB .pos files (docs/data-formats.md, "RTKLIB .pos"): the reader and the
// writer. Their records are stamped with absolute GPS time (gps_time.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "imanav/io/fields.hpp"
#include "imanav/io/gps_time.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/io/validation.hpp"
#include "imanav/nav/types.hpp"
#include "imanav/time.hpp"

namespace imanav::io {

// Streams GNSS solutions from an RTKLIB .pos file (RTKPOST / RNX2RTKP output)
// in the lat/lon/height-in-degrees format, optionally with velocity columns.
// Supported and rejected variants: docs/data-formats.md, "RTKLIB .pos".
struct RtklibPosOptions {
  // Quality flags Q that make a fix valid (1 fix, 2 float, 3 sbas, 4 dgps,
  // 5 single, 6 ppp); other records are kept with valid = false.
  std::vector<int> valid_quality{1, 2, 3, 4, 5, 6};
  // Absolute GPS time (gps_time.hpp) that becomes t = 0; default: the first record.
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

// Writes an RTKLIB .pos file as RTKPOST writes it with 'Solution Format:
// Lat/Lon/Height', latitude/longitude in decimal degrees, time system GPST,
// blank separator, header on: the '%' header lines, the column header line,
// then per solution the time, latitude(deg) longitude(deg) height(m) Q ns
// sdn sde sdu sdne sdeu sdun age(s) ratio and, with velocity, vn ve vu sdvn
// sdve sdvu sdvne sdveu sdvun, in RTKLIB's widths and precisions
// (docs/data-formats.md, "RTKLIB .pos writer"). RtklibPosReader reads it back.
struct RtklibPosWriterOptions {
  RtklibTimeFormat time_format = RtklibTimeFormat::Calendar;  // RTKLIB's default
  int time_decimals = 3;        // decimals of the seconds, 0..9 (RTKLIB 'timeu', default 3)
  bool velocity = true;         // the velocity columns (RTKLIB 'outvel')
  Timestamp epoch_gps = 0;      // absolute GPS time (gps_time.hpp) of t = 0
  std::string program = "imanav";     // the '% program' header line
  std::vector<std::string> comments;  // further header lines, each written after "% "
};

// One solution line. The standard deviations are RTKLIB's: sdn = sqrt(Q_nn),
// ..., sdne = sign(Q_en) sqrt(|Q_en|), sdeu from Q_eu, sdun from Q_nu.
struct RtklibSolution {
  Timestamp t = 0;
  Eigen::Vector3d llh = Eigen::Vector3d::Zero();          // rad, rad, m
  Eigen::Vector3d vel_enu = Eigen::Vector3d::Zero();      // m/s
  Eigen::Matrix3d pos_cov_enu = Eigen::Matrix3d::Zero();  // m^2, E N U
  Eigen::Matrix3d vel_cov_enu = Eigen::Matrix3d::Zero();  // (m/s)^2, E N U
  int quality = 5;       // Q: 1 fix, 2 float, 3 sbas, 4 dgps, 5 single, 6 ppp
  int satellites = 0;    // ns
  double age_s = 0.0;    // differential age
  double ratio = 0.0;    // ambiguity ratio
};

class LineFile;

class RtklibPosWriter {
 public:
  // Creates the file and writes the header; throws DataError when it cannot.
  explicit RtklibPosWriter(const std::filesystem::path& file, RtklibPosWriterOptions options = {});
  ~RtklibPosWriter();
  RtklibPosWriter(const RtklibPosWriter&) = delete;
  RtklibPosWriter& operator=(const RtklibPosWriter&) = delete;

  // Throws DataError (file and the line that would have been written) for a
  // NaN or infinite value, a Q outside 0..6, a time before the GPS epoch or
  // a time not later than the previous one at the written precision.
  void write(const RtklibSolution& solution);
  // Flushes and closes; throws DataError when anything failed to reach the file.
  void close();
  std::size_t recordsWritten() const { return records_; }

 private:
  void appendTime(Timestamp rounded_gps_time);

  RtklibPosWriterOptions options_;
  std::unique_ptr<LineFile> file_;
  std::string line_;
  Timestamp time_unit_ = 1;  // ns per unit of the last written decimal
  std::size_t records_ = 0;
  Timestamp last_time_ = 0;  // rounded absolute time of the last record
};

}  // namespace imanav::io
