// RtklibPosWriter: RTKLIB .pos files in the Lat/Lon/Height (degrees) format.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/gps_time.hpp"
#include "imanav/io/rtklib.hpp"
#include "line_file.hpp"

namespace imanav::io {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// RTKLIB's SQRT (0 for a negative variance) and sqvar (signed root of a covariance).
double sqrtVariance(double v) { return v > 0.0 ? std::sqrt(v) : 0.0; }
double signedRoot(double c) { return c < 0.0 ? -std::sqrt(-c) : std::sqrt(c); }

// The six RTKLIB standard deviations of an ENU covariance: n, e, u, ne, eu, un.
void appendDeviations(std::string& line, const Eigen::Matrix3d& q, const char* first_format, const char* format) {
  const double values[6] = {sqrtVariance(q(1, 1)), sqrtVariance(q(0, 0)), sqrtVariance(q(2, 2)),
                            signedRoot(q(0, 1)),   signedRoot(q(0, 2)),   signedRoot(q(1, 2))};
  for (int i = 0; i < 6; ++i) appendPrintf(line, i == 0 ? first_format : format, values[i]);
}

Timestamp unitOf(int decimals) {
  Timestamp unit = 1;
  for (int i = decimals; i < 9; ++i) unit *= 10;
  return unit;
}

}  // namespace

RtklibPosWriter::RtklibPosWriter(const std::filesystem::path& file, RtklibPosWriterOptions options)
    : options_(std::move(options)) {
  if (options_.time_decimals < 0 || options_.time_decimals > 9) {
    throw DataError(file.string(), 0, 0, "time_decimals " + std::to_string(options_.time_decimals) + " outside 0..9");
  }
  time_unit_ = unitOf(options_.time_decimals);
  file_ = std::make_unique<LineFile>(file);
  line_.reserve(320);
  std::string header = "% program   : " + options_.program + "\n";
  for (const auto& comment : options_.comments) header += "% " + comment + "\n";
  header += "% (lat/lon/height=WGS84/ellipsoidal,Q=1:fix,2:float,3:sbas,4:dgps,5:single,6:ppp,ns=# of satellites)\n";
  const int time_width = (options_.time_format == RtklibTimeFormat::Calendar ? 16 : 8) + options_.time_decimals + 1;
  line_.clear();
  appendPrintf(line_, "%%  %-*s ", time_width, "GPST");
  appendPrintf(line_, "%14s %14s %10s %3s %3s %8s %8s %8s %8s %8s %8s %6s %6s", "latitude(deg)", "longitude(deg)",
                  "height(m)", "Q", "ns", "sdn(m)", "sde(m)", "sdu(m)", "sdne(m)", "sdeu(m)", "sdun(m)", "age(s)", "ratio");
  if (options_.velocity) {
    appendPrintf(line_, " %10s %10s %10s %9s %8s %8s %8s %8s %8s", "vn(m/s)", "ve(m/s)", "vu(m/s)", "sdvn", "sdve",
                    "sdvu", "sdvne", "sdveu", "sdvun");
  }
  header += line_ + "\n";
  file_->put(header);
}

RtklibPosWriter::~RtklibPosWriter() = default;

void RtklibPosWriter::appendTime(Timestamp t) {
  const int decimals = options_.time_decimals;
  Timestamp seconds_nanos = 0;
  if (options_.time_format == RtklibTimeFormat::Calendar) {
    const GpsCalendarTime c = gpsCalendarTime(t);
    appendPrintf(line_, "%04d/%02d/%02d %02d:%02d:", c.year, c.month, c.day, c.hour, c.minute);
    seconds_nanos = c.nanos_of_minute;
    appendPrintf(line_, "%02lld", static_cast<long long>(seconds_nanos / kNanosPerSecond));
  } else {
    const GpsWeekTime w = gpsWeekTime(t);
    seconds_nanos = w.nanos_of_week;
    const long long whole = static_cast<long long>(seconds_nanos / kNanosPerSecond);
    // RTKLIB's "%4d %*.*f": the whole seconds right-aligned in 6 characters.
    appendPrintf(line_, "%4lld %6lld", static_cast<long long>(w.week), whole);
  }
  if (decimals > 0) {
    // The leading `decimals` digits of the nine of the nanoseconds (the time is already rounded).
    Timestamp fraction = seconds_nanos % kNanosPerSecond;
    char digits[9];
    for (int i = 8; i >= 0; --i) {
      digits[i] = static_cast<char>('0' + fraction % 10);
      fraction /= 10;
    }
    line_ += '.';
    line_.append(digits, static_cast<std::size_t>(decimals));
  }
}

void RtklibPosWriter::write(const RtklibSolution& s) {
  const std::size_t line = file_->linesWritten() + 1;
  const std::string& name = file_->fileName();
  const bool finite = s.llh.allFinite() && s.pos_cov_enu.allFinite() && std::isfinite(s.age_s) &&
                      std::isfinite(s.ratio) && (!options_.velocity || (s.vel_enu.allFinite() && s.vel_cov_enu.allFinite()));
  if (!finite) {
    throw DataError(name, line, 0, "refusing to write a NaN or infinite value at t = " + formatSeconds(s.t) + " s",
                    "the navigation solution diverged");
  }
  if (s.quality < 0 || s.quality > 6) {
    throw DataError(name, line, 0, "quality Q " + std::to_string(s.quality) + " outside 0..6",
                    "RTKLIB's Q: 1 fix, 2 float, 3 sbas, 4 dgps, 5 single, 6 ppp");
  }
  if (s.satellites < 0 || s.satellites > 999) {
    throw DataError(name, line, 0, "satellite count " + std::to_string(s.satellites) + " outside 0..999");
  }
  const Timestamp gps_time = options_.epoch_gps + s.t;
  if (gps_time < 0) {
    throw DataError(name, line, 0, "time " + formatSeconds(s.t) + " s is before the GPS epoch",
                    "check the GPS week and seconds of week of t = 0");
  }
  const Timestamp rounded = (gps_time + time_unit_ / 2) / time_unit_ * time_unit_;
  if (records_ > 0 && rounded <= last_time_) {
    throw DataError(name, line, 0,
                    "refusing to write time " + formatSeconds(s.t) + " s: at " + std::to_string(options_.time_decimals) +
                        " decimals it is not later than the previous record",
                    "the solutions of one file must have increasing times; write more decimals (time_decimals)");
  }
  line_.clear();
  appendTime(rounded);
  appendPrintf(line_, " %14.9f %14.9f %10.4f %3d %3d", s.llh.x() * kDegPerRad, s.llh.y() * kDegPerRad, s.llh.z(),
                  s.quality, s.satellites);
  appendDeviations(line_, s.pos_cov_enu, " %8.4f", " %8.4f");
  appendPrintf(line_, " %6.2f %6.1f", s.age_s, s.ratio);
  if (options_.velocity) {
    appendPrintf(line_, " %10.5f %10.5f %10.5f", s.vel_enu.y(), s.vel_enu.x(), s.vel_enu.z());
    appendDeviations(line_, s.vel_cov_enu, " %9.5f", " %8.5f");
  }
  line_ += '\n';
  file_->put(line_);
  last_time_ = rounded;
  ++records_;
}

void RtklibPosWriter::close() { file_->close(); }

}  // namespace imanav::io
