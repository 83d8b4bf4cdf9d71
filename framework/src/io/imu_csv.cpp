#include "imanav/io/imu_csv.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

#include <Eigen/LU>

#include "imanav/base/config_reader.hpp"
#include "imanav/io/data_error.hpp"
#include "imanav/io/physical_bounds.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/text_table.hpp"

namespace imanav::io {

std::int64_t nanosPerUnit(TimeUnit unit) {
  switch (unit) {
    case TimeUnit::Seconds: return 1'000'000'000;
    case TimeUnit::Milliseconds: return 1'000'000;
    case TimeUnit::Microseconds: return 1'000;
    case TimeUnit::Nanoseconds: return 1;
  }
  return 1'000'000'000;
}

bool isIncrement(GyroUnit unit) { return unit == GyroUnit::RadIncrement || unit == GyroUnit::DegIncrement; }

bool isIncrement(AccelUnit unit) { return unit == AccelUnit::MetersPerSecondIncrement; }

std::optional<TimeUnit> timeUnitFromName(std::string_view name) {
  if (name == "s") return TimeUnit::Seconds;
  if (name == "ms") return TimeUnit::Milliseconds;
  if (name == "us") return TimeUnit::Microseconds;
  if (name == "ns") return TimeUnit::Nanoseconds;
  return std::nullopt;
}

std::optional<GyroUnit> gyroUnitFromName(std::string_view name) {
  if (name == "rad/s") return GyroUnit::RadPerSecond;
  if (name == "deg/s") return GyroUnit::DegPerSecond;
  if (name == "rad") return GyroUnit::RadIncrement;
  if (name == "deg") return GyroUnit::DegIncrement;
  return std::nullopt;
}

std::optional<AccelUnit> accelUnitFromName(std::string_view name) {
  if (name == "m/s^2" || name == "m/s2") return AccelUnit::MetersPerSecond2;
  if (name == "g") return AccelUnit::StandardGravity;
  if (name == "m/s") return AccelUnit::MetersPerSecondIncrement;
  return std::nullopt;
}

Eigen::Matrix3d axisMappingFromNames(const std::array<std::string_view, 3>& body_axes_in_sensor_axes) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  std::array<bool, 3> used{false, false, false};
  for (int row = 0; row < 3; ++row) {
    std::string_view name = body_axes_in_sensor_axes[static_cast<std::size_t>(row)];
    double sign = 1.0;
    if (!name.empty() && (name.front() == '-' || name.front() == '+')) {
      sign = name.front() == '-' ? -1.0 : 1.0;
      name.remove_prefix(1);
    }
    int column = -1;
    if (name == "x" || name == "X") column = 0;
    if (name == "y" || name == "Y") column = 1;
    if (name == "z" || name == "Z") column = 2;
    if (column < 0) {
      throw std::invalid_argument("'" + std::string(body_axes_in_sensor_axes[static_cast<std::size_t>(row)]) +
                                  "' is not an axis name (x, y, z with an optional sign)");
    }
    if (used[static_cast<std::size_t>(column)]) {
      throw std::invalid_argument("sensor axis '" + std::string(name) + "' is used twice");
    }
    used[static_cast<std::size_t>(column)] = true;
    m(row, column) = sign;
  }
  if (m.determinant() < 0.0) {
    throw std::invalid_argument("the mapping mirrors the frame (determinant -1); flip the sign of one axis");
  }
  return m;
}

std::string rotationMatrixProblem(const Eigen::Matrix3d& m) {
  if (!m.allFinite()) return "the matrix has non-finite entries";
  if (!(m.transpose() * m).isApprox(Eigen::Matrix3d::Identity(), 1e-6)) return "the matrix is not orthonormal";
  if (m.determinant() < 0.0) return "the matrix mirrors the frame (determinant -1)";
  return {};
}

namespace {

ColumnRef columnFrom(const ConfigNode& node) {
  if (!node.isScalar()) failAt(node, "expected a column name or a 0-based column index");
  if (!node.quoted()) {
    const Parsed<std::int64_t> index = parseInteger(node.scalar());
    if (index.value) {
      if (*index.value < 0 || *index.value > 100000) failAt(node, "column index out of range");
      return ColumnRef::byIndex(static_cast<int>(*index.value));
    }
  }
  if (node.scalar().empty()) failAt(node, "empty column name");
  return ColumnRef::byName(node.scalar());
}

std::array<ColumnRef, 3> columnTripleFrom(const ConfigNode& node) {
  if (!node.isSequence() || node.items().size() != 3) {
    failAt(node, "expected three columns [x, y, z] (header names or 0-based indices)");
  }
  const auto& items = node.items();
  return {columnFrom(*items[0]), columnFrom(*items[1]), columnFrom(*items[2])};
}

Eigen::Matrix3d axesFrom(const ConfigNode& node) {
  if (!node.isSequence() || node.items().size() != 3) {
    failAt(node, "axes must be three signed axis names like [x, -y, -z] or a 3x3 matrix");
  }
  const auto& rows = node.items();
  if (rows[0]->isScalar()) {
    try {
      return axisMappingFromNames({configText(*rows[0]), configText(*rows[1]), configText(*rows[2])});
    } catch (const std::invalid_argument& e) {
      failAt(node, std::string("axes: ") + e.what());
    }
  }
  Eigen::Matrix3d m;
  for (int row = 0; row < 3; ++row) {
    const auto values = configNumberList(*rows[static_cast<std::size_t>(row)], 3);
    m.row(row) << values[0], values[1], values[2];
  }
  const std::string problem = rotationMatrixProblem(m);
  if (!problem.empty()) failAt(node, "axes: " + problem, "body = M * sensor, M a rotation");
  return m;
}

template <class Unit>
Unit unitFrom(const ConfigMap& map, const std::string& key, Unit fallback, std::optional<Unit> (*lookup)(std::string_view),
              const char* choices) {
  if (!map.has(key)) return fallback;
  const std::string name = map.text(key);
  const std::optional<Unit> unit = lookup(name);
  if (!unit) map.failAtKey(key, key + ": unknown unit '" + name + "'", std::string("use one of ") + choices);
  return *unit;
}

ImuColumnSet imuFrom(const ConfigNodePtr& node, const Eigen::Matrix3d& default_axes) {
  const ConfigMap map(node, "imus entry");
  map.rejectUnknownKeys({"index", "gyro", "accel", "axes"});
  ImuColumnSet imu;
  imu.imu_index = static_cast<int>(map.integer("index"));
  if (imu.imu_index < 0) map.failAtKey("index", "index must not be negative");
  imu.gyro = columnTripleFrom(*map.required("gyro"));
  imu.accel = columnTripleFrom(*map.required("accel"));
  imu.sensor_to_body = map.has("axes") ? axesFrom(*map.required("axes")) : default_axes;
  return imu;
}

}  // namespace

ImuCsvOptions ImuCsvOptions::fromConfig(const ConfigNodePtr& node) {
  const ConfigMap map(node, "IMU CSV options");
  map.rejectUnknownKeys({"file", "delimiter", "header", "column_count", "time_column", "time_unit", "time_offset_s", "gyro_unit",
                         "accel_unit", "standard_gravity", "axes", "imu_index", "gyro", "accel", "imus", "validation"});
  ImuCsvOptions options;
  options.file = map.text("file");
  {
    std::filesystem::path data = options.file;
    if (data.is_relative() && !map.source().empty()) data = std::filesystem::path(map.source()).parent_path() / data;
    std::error_code ec;
    const auto type = std::filesystem::status(data, ec).type();
    if (!ec && type != std::filesystem::file_type::not_found && !isDataFileType(type))
      map.failAtKey("file", "file: " + data.string() + " is not a regular file (a directory, device or socket)",
                    "name the IMU data file; a relative path is taken from this file's folder");
  }
  const std::string delimiter = map.text("delimiter", "comma");
  if (delimiter == "comma") {
    options.delimiter = Delimiter::Comma;
  } else if (delimiter == "whitespace") {
    options.delimiter = Delimiter::Whitespace;
  } else {
    map.failAtKey("delimiter", "delimiter: unknown value '" + delimiter + "'", "use comma or whitespace");
  }
  options.has_header = map.flag("header", true);
  const std::int64_t column_count = map.integer("column_count", 0);
  if (column_count < 0 || column_count > 100000) map.failAtKey("column_count", "column_count out of range");
  options.column_count = static_cast<std::size_t>(column_count);
  if (map.has("time_column")) options.time_column = columnFrom(*map.required("time_column"));
  options.time_unit = unitFrom(map, "time_unit", TimeUnit::Seconds, timeUnitFromName, "s, ms, us, ns");
  options.time_offset_s = map.number("time_offset_s", 0.0);
  options.gyro_unit = unitFrom(map, "gyro_unit", GyroUnit::RadPerSecond, gyroUnitFromName, "rad/s, deg/s, rad, deg");
  options.accel_unit = unitFrom(map, "accel_unit", AccelUnit::MetersPerSecond2, accelUnitFromName, "m/s^2, g, m/s");
  options.standard_gravity = map.number("standard_gravity", options.standard_gravity);
  if (options.standard_gravity <= 0.0) map.failAtKey("standard_gravity", "standard_gravity must be positive");
  const Eigen::Matrix3d axes = map.has("axes") ? axesFrom(*map.required("axes")) : Eigen::Matrix3d::Identity();

  if (map.has("imus")) {
    for (const char* key : {"imu_index", "gyro", "accel"}) {
      if (map.has(key)) {
        map.failAtKey(key, std::string(key) + " cannot be combined with imus",
                      "list every IMU's columns under imus, or describe a single IMU with imu_index, gyro, accel");
      }
    }
    options.imus.clear();
    std::set<int> indices;
    for (const auto& entry : map.sequence("imus")) {
      options.imus.push_back(imuFrom(entry, axes));
      if (!indices.insert(options.imus.back().imu_index).second) {
        failAt(*entry, "IMU index " + std::to_string(options.imus.back().imu_index) + " appears twice");
      }
    }
  } else {
    ImuColumnSet& imu = options.imus.front();
    imu.imu_index = static_cast<int>(map.integer("imu_index", 0));
    if (imu.imu_index < 0) map.failAtKey("imu_index", "imu_index must not be negative");
    if (map.has("gyro")) imu.gyro = columnTripleFrom(*map.required("gyro"));
    if (map.has("accel")) imu.accel = columnTripleFrom(*map.required("accel"));
    imu.sensor_to_body = axes;
  }
  if (map.has("validation")) options.validation = validationFrom(map.map("validation"), options.validation);
  return options;
}

std::vector<ImuCsvOptions> loadImuCsvOptions(const std::filesystem::path& yaml_file) {
  const ConfigNodePtr root = ConfigNode::loadFile(yaml_file.string());
  std::vector<ImuCsvOptions> all;
  if (root->isSequence()) {
    for (const auto& entry : root->items()) all.push_back(ImuCsvOptions::fromConfig(entry));
  } else {
    all.push_back(ImuCsvOptions::fromConfig(root));
  }
  for (auto& options : all) {
    if (options.file.is_relative()) options.file = yaml_file.parent_path() / options.file;
  }
  return all;
}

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

bool ImuCsvReader::plausible(const Row& row, double gyro_factor, double accel_factor) {
  // Each raw value in SI (physical_bounds.hpp); the axis mapping keeps the per-axis bound meaningful.
  for (std::size_t k = 0; k < imus_.size(); ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const std::size_t a = static_cast<std::size_t>(axis);
      const double w = raw_[k].gyro[axis] * gyro_factor, f = raw_[k].accel[axis] * accel_factor;
      const bool gyro = std::abs(w) > bounds::kAngularRate;
      if (!gyro && std::abs(f) <= bounds::kSpecificForce) continue;
      const std::string what = gyro ? "angular rate" : "specific force";
      const char* unit = gyro ? " rad/s" : " m/s^2";
      table_.reject(row.fieldError(gyro ? imus_[k].gyro[a] : imus_[k].accel[a],
                                   what + " " + describeDouble(gyro ? w : f) + unit + " (in SI) is beyond any physical value (|" +
                                       what + "| <= " + describeDouble(gyro ? bounds::kAngularRate : bounds::kSpecificForce) +
                                       unit + ")",
                                   "a corrupt record, or a unit other than the one declared (gyro_unit, accel_unit)"));
      return false;
    }
  }
  return true;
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
    if (!plausible(row, gyro_factor, accel_factor)) continue;
    for (std::size_t k = 0; k < imus_.size(); ++k) {
      nav::ImuMeasurement m;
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

std::optional<nav::ImuMeasurement> ImuCsvReader::next() {
  if (pending_.empty() && !readNextLine()) return std::nullopt;
  nav::ImuMeasurement m = pending_.front();
  pending_.pop_front();
  return m;
}

}  // namespace imanav::io
