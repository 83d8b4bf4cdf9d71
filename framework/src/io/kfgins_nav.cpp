// KF-GINS attitude conventions and the navigation result file (navresult.nav).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/physical_bounds.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/gps_time.hpp"
#include "imanav/io/kfgins.hpp"
#include "line_file.hpp"

namespace imanav::io {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr std::size_t kNavColumns = 11;

// KF-GINS writes every value as "%-15.9f " (left-aligned in 15 characters,
// one blank after). appendFixed gives exactly printf's digits at a fraction
// of its cost (printf was a third of an imported run).
void appendColumn(std::string& line, double value) {
  const std::size_t start = line.size();
  appendFixed(line, value, 9);
  const std::size_t written = line.size() - start;
  if (written < 15) line.append(15 - written, ' ');
  line += ' ';
}

// The seconds of week exactly from the integer nanoseconds, padded as "%-15.9f ".
void appendSecondsColumn(std::string& line, Timestamp nanos) {
  const std::size_t start = line.size();
  appendSeconds(line, nanos);
  const std::size_t written = line.size() - start;
  if (written < 15) line.append(15 - written, ' ');
  line += ' ';
}

}  // namespace

KfGinsAttitude kfginsAttitude(const Eigen::Quaterniond& q_nb) {
  const Eigen::Matrix3d m = kfginsFrdToRfu();
  const Eigen::Matrix3d c = m * q_nb.toRotationMatrix() * m;  // C_frd^ned
  KfGinsAttitude a;
  a.pitch = std::atan2(-c(2, 0), std::hypot(c(2, 1), c(2, 2)));
  if (std::abs(c(2, 0)) > 1.0 - 1e-12) {
    // Gimbal lock: only yaw - roll (pitch up) or yaw + roll (pitch down) is defined.
    a.roll = 0.0;
    a.yaw = std::atan2(-c(0, 1), c(1, 1));
  } else {
    a.roll = std::atan2(c(2, 1), c(2, 2));
    a.yaw = std::atan2(c(1, 0), c(0, 0));
  }
  if (a.yaw < 0.0) a.yaw += 2.0 * std::numbers::pi;
  if (a.yaw >= 2.0 * std::numbers::pi) a.yaw = 0.0;
  return a;
}

Eigen::Quaterniond quatFromKfginsAttitude(const KfGinsAttitude& attitude) {
  const Eigen::Matrix3d c = (Eigen::AngleAxisd(attitude.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(attitude.pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(attitude.roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Matrix3d m = kfginsFrdToRfu();
  return Eigen::Quaterniond(m * c * m).normalized();
}

KfGinsNavWriter::KfGinsNavWriter(const std::filesystem::path& file, KfGinsNavWriterOptions options)
    : options_(options), file_(std::make_unique<LineFile>(file)) {
  line_.reserve(kNavColumns * 24);
}

KfGinsNavWriter::~KfGinsNavWriter() = default;

void KfGinsNavWriter::write(const nav::NavState& state) {
  const std::size_t line = file_->linesWritten() + 1;
  if (records_ > 0 && state.t <= last_t_) {
    throw DataError(file_->fileName(), line, 0,
                    "refusing to write time " + formatSeconds(state.t) + " s after " + formatSeconds(last_t_) + " s",
                    "the states of one file must have strictly increasing times");
  }
  const Timestamp gps_time = options_.epoch_gps + state.t;
  if (gps_time < 0) {
    throw DataError(file_->fileName(), line, 0, "time " + formatSeconds(state.t) + " s is before the GPS epoch",
                    "check the GPS week and seconds of week of t = 0");
  }
  const KfGinsAttitude a = kfginsAttitude(state.q_nb);
  const Eigen::Vector3d vel_ned = nedToEnu(state.vel_enu);  // the swap is its own inverse
  const double values[] = {state.llh.x() * kDegPerRad, state.llh.y() * kDegPerRad, state.llh.z(),
                           vel_ned.x(), vel_ned.y(), vel_ned.z(),
                           a.roll * kDegPerRad, a.pitch * kDegPerRad, a.yaw * kDegPerRad};
  if (!std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); }) ||
      !state.q_nb.coeffs().allFinite()) {
    throw DataError(file_->fileName(), line, 0, "refusing to write a NaN or infinite value at t = " + formatSeconds(state.t) + " s",
                    "the navigation solution diverged");
  }
  const GpsWeekTime week_time = gpsWeekTime(gps_time);
  line_.clear();
  appendColumn(line_, static_cast<double>(week_time.week));
  appendSecondsColumn(line_, week_time.nanos_of_week);
  for (const double v : values) appendColumn(line_, v);
  line_ += '\n';
  file_->put(line_);
  last_t_ = state.t;
  ++records_;
}

void KfGinsNavWriter::close() { file_->close(); }

namespace {

TableLayout navLayout() {
  TableLayout layout;
  layout.delimiter = Delimiter::Whitespace;
  layout.has_header = false;
  layout.column_count = kNavColumns;
  return layout;
}

}  // namespace

KfGinsNavReader::KfGinsNavReader(const std::filesystem::path& file, KfGinsNavOptions options)
    : options_(std::move(options)), epoch_(fromSeconds(options_.epoch_s)), table_(file, navLayout(), options_.validation) {}

nav::NavState KfGinsNavReader::decode(const Row& row) const {
  const double week = row.number(0);
  if (week < 0.0 || week != std::floor(week)) throw row.fieldError(0, "the GPS week must be a whole number >= 0");
  nav::NavState s;
  s.t = row.time(1, kNanosPerSecond) - epoch_;
  const double latitude_deg = row.number(2);
  if (std::abs(latitude_deg) > 90.0) throw row.fieldError(2, "latitude outside [-90, 90] deg");
  s.llh = Eigen::Vector3d(latitude_deg * kRadPerDeg, row.number(3) * kRadPerDeg,
                          row.numberWithin(4, bounds::kHeight, "height", "m"));
  s.vel_enu = nedToEnu(Eigen::Vector3d(row.numberWithin(5, bounds::kSpeed, "velocity", "m/s"),
                                       row.numberWithin(6, bounds::kSpeed, "velocity", "m/s"),
                                       row.numberWithin(7, bounds::kSpeed, "velocity", "m/s")));
  KfGinsAttitude a;
  a.roll = row.number(8) * kRadPerDeg;
  a.pitch = row.number(9) * kRadPerDeg;
  if (std::abs(row.number(9)) > 90.0) throw row.fieldError(9, "pitch outside [-90, 90] deg");
  a.yaw = row.number(10) * kRadPerDeg;
  s.q_nb = quatFromKfginsAttitude(a);
  return s;
}

std::optional<nav::NavState> KfGinsNavReader::next() {
  return nextCheckedRecord(
      table_, [this](const Row& row) { return decode(row); }, [](const nav::NavState& s) { return s.t; }, 1);
}

}  // namespace imanav::io
