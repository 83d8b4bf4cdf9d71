#include "imanav/nav/io/imu_csv_reader.hpp"

#include <algorithm>
#include <numbers>
#include <utility>

#include "imanav/nav/io/data_error.hpp"
#include "imanav/nav/io/number_format.hpp"

namespace imanav::nav::io {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TableLayout layoutOf(const ImuCsvOptions& options) {
  TableLayout layout;
  layout.delimiter = options.delimiter;
  layout.has_header = options.has_header;
  layout.column_count = options.column_count;
  return layout;
}

double gyroScale(GyroUnit unit) {
  return unit == GyroUnit::DegPerSecond || unit == GyroUnit::DegIncrement ? kRadPerDeg : 1.0;
}

double accelScale(AccelUnit unit, double standard_gravity) {
  return unit == AccelUnit::StandardGravity ? standard_gravity : 1.0;
}

}  // namespace

ImuCsvReader::ImuCsvReader(ImuCsvOptions options)
    : options_(std::move(options)),
      table_(options_.file, layoutOf(options_), options_.validation),
      time_offset_(fromSeconds(options_.time_offset_s)) {
  if (options_.imus.empty()) {
    throw DataError(table_.fileName(), 0, 0, "no IMU columns configured", "list at least one IMU in ImuCsvOptions::imus");
  }
  time_field_ = resolve(options_.time_column);
  highest_field_ = time_field_;
  for (const auto& imu : options_.imus) {
    ResolvedImu resolved;
    resolved.imu_index = imu.imu_index;
    for (std::size_t axis = 0; axis < 3; ++axis) {
      resolved.gyro[axis] = resolve(imu.gyro[axis]);
      resolved.accel[axis] = resolve(imu.accel[axis]);
      highest_field_ = std::max({highest_field_, resolved.gyro[axis], resolved.accel[axis]});
    }
    resolved.sensor_to_body = imu.sensor_to_body;
    imus_.push_back(resolved);
  }
  raw_.resize(imus_.size());
}

std::size_t ImuCsvReader::resolve(const ColumnRef& column) const {
  const auto& header = table_.header();
  if (column.name.empty()) {
    if (column.index < 0) throw DataError(table_.fileName(), 0, 0, "a column has neither a name nor an index");
    const auto index = static_cast<std::size_t>(column.index);
    if (options_.has_header && index >= header.size()) {
      throw DataError(table_.fileName(), table_.headerLineNumber(), 0,
                      "column index " + std::to_string(index) + " is beyond the header's " +
                          std::to_string(header.size()) + " columns",
                      "column indices count from 0");
    }
    return index;
  }
  if (!options_.has_header) {
    throw DataError(table_.fileName(), 0, 0, "column '" + column.name + "' is chosen by name but the file has no header",
                    "use 0-based column indices, or set header: true");
  }
  const auto found = std::find(header.begin(), header.end(), column.name);
  if (found == header.end()) {
    std::string names;
    for (const auto& name : header) names.append(names.empty() ? "" : ", ").append(name);
    throw DataError(table_.fileName(), table_.headerLineNumber(), 0,
                    "the header has no column named '" + column.name + "'", "the header names: " + names);
  }
  if (std::find(found + 1, header.end(), column.name) != header.end()) {
    throw DataError(table_.fileName(), table_.headerLineNumber(), 0,
                    "the header names column '" + column.name + "' more than once", "choose the column by index");
  }
  return static_cast<std::size_t>(found - header.begin());
}

void ImuCsvReader::checkIndicesFitRow() {
  if (row_width_checked_) return;
  row_width_checked_ = true;
  if (highest_field_ < table_.columnCount()) return;
  throw table_.row().lineError("the configuration uses column index " + std::to_string(highest_field_) +
                                   " but the rows have " + std::to_string(table_.columnCount()) + " fields",
                               "column indices count from 0");
}

std::optional<double> ImuCsvReader::sampleInterval(Timestamp t, Admission admission) {
  const bool increments = isIncrement(options_.gyro_unit) || isIncrement(options_.accel_unit);
  const std::optional<Timestamp> previous = std::exchange(previous_t_, t);
  if (!increments) return 1.0;
  const Timestamp nominal = table_.nominalInterval();
  if (!previous || admission == Admission::AcceptedAfterGap) {
    if (nominal > 0) return toSeconds(nominal);
    table_.report().countSkipped(table_.row().lineError("first increment sample skipped: its interval is unknown",
                                                        "set validation.nominal_interval_s to keep it")
                                     .what());
    return std::nullopt;
  }
  return toSeconds(t - *previous);
}

bool ImuCsvReader::readNextLine() {
  while (table_.nextRow()) {
    checkIndicesFitRow();
    const Row row = table_.row();
    Timestamp t = 0;
    try {
      t = row.time(time_field_, nanosPerUnit(options_.time_unit)) + time_offset_;
      for (std::size_t k = 0; k < imus_.size(); ++k) {
        for (int axis = 0; axis < 3; ++axis) {
          raw_[k].gyro[axis] = row.number(imus_[k].gyro[static_cast<std::size_t>(axis)]);
          raw_[k].accel[axis] = row.number(imus_[k].accel[static_cast<std::size_t>(axis)]);
        }
      }
    } catch (const DataError& error) {
      table_.reject(error);
      continue;
    }
    const Admission admission = table_.admit(t, time_field_);
    if (admission == Admission::Skipped) continue;
    const std::optional<double> interval = sampleInterval(t, admission);
    if (!interval) continue;
    const double gyro_factor = gyroScale(options_.gyro_unit) / (isIncrement(options_.gyro_unit) ? *interval : 1.0);
    const double accel_factor = accelScale(options_.accel_unit, options_.standard_gravity) /
                                (isIncrement(options_.accel_unit) ? *interval : 1.0);
    for (std::size_t k = 0; k < imus_.size(); ++k) {
      ImuMeasurement m;
      m.t = t;
      m.imu_index = imus_[k].imu_index;
      m.gyro = imus_[k].sensor_to_body * (raw_[k].gyro * gyro_factor);
      m.accel = imus_[k].sensor_to_body * (raw_[k].accel * accel_factor);
      pending_.push_back(m);
    }
    table_.deliver(t, imus_.size());
    return true;
  }
  table_.finish();
  return false;
}

std::optional<ImuMeasurement> ImuCsvReader::next() {
  if (pending_.empty() && !readNextLine()) return std::nullopt;
  ImuMeasurement m = pending_.front();
  pending_.pop_front();
  return m;
}

}  // namespace imanav::nav::io
