#include "imanav/nav/io/imu_csv_options.hpp"

#include <set>
#include <stdexcept>

#include "imanav/nav/io/axis_mapping.hpp"
#include "imanav/nav/io/validation_yaml.hpp"
#include "imanav/nav/io/yaml_map_reader.hpp"

namespace imanav::nav::io {
namespace {

ColumnRef columnFrom(const YAML::Node& node, const std::string& source) {
  if (!node.IsScalar()) throw configErrorAt(source, node, "expected a column name or a 0-based column index");
  const bool quoted = node.Tag() == "!";
  if (!quoted) {
    const Parsed<std::int64_t> index = parseInteger(node.Scalar());
    if (index.value) {
      if (*index.value < 0 || *index.value > 100000) throw configErrorAt(source, node, "column index out of range");
      return ColumnRef::byIndex(static_cast<int>(*index.value));
    }
  }
  if (node.Scalar().empty()) throw configErrorAt(source, node, "empty column name");
  return ColumnRef::byName(node.Scalar());
}

std::array<ColumnRef, 3> columnTripleFrom(const YAML::Node& node, const std::string& source) {
  if (!node.IsSequence() || node.size() != 3) {
    throw configErrorAt(source, node, "expected three columns [x, y, z] (header names or 0-based indices)");
  }
  return {columnFrom(node[0], source), columnFrom(node[1], source), columnFrom(node[2], source)};
}

Eigen::Matrix3d axesFrom(const YAML::Node& node, const std::string& source) {
  if (!node.IsSequence() || node.size() != 3) {
    throw configErrorAt(source, node, "axes must be three signed axis names like [x, -y, -z] or a 3x3 matrix");
  }
  if (node[0].IsScalar()) {
    const std::array<std::string, 3> names{yamlText(node[0], source), yamlText(node[1], source),
                                           yamlText(node[2], source)};
    try {
      return axisMappingFromNames({names[0], names[1], names[2]});
    } catch (const std::invalid_argument& e) {
      throw configErrorAt(source, node, std::string("axes: ") + e.what());
    }
  }
  Eigen::Matrix3d m;
  for (int row = 0; row < 3; ++row) {
    const auto values = yamlNumberList(node[static_cast<std::size_t>(row)], source, 3);
    m.row(row) << values[0], values[1], values[2];
  }
  const std::string problem = rotationMatrixProblem(m);
  if (!problem.empty()) throw configErrorAt(source, node, "axes: " + problem, "body = M * sensor, M a rotation");
  return m;
}

template <class Unit>
Unit unitFrom(const YamlMapReader& map, const std::string& key, Unit fallback, std::optional<Unit> (*lookup)(std::string_view),
              const char* choices) {
  if (!map.has(key)) return fallback;
  const std::string name = map.text(key);
  const std::optional<Unit> unit = lookup(name);
  if (!unit) map.fail(map.required(key), key + ": unknown unit '" + name + "'", std::string("use one of ") + choices);
  return *unit;
}

ImuColumnSet imuFrom(const YAML::Node& node, const std::string& source, const Eigen::Matrix3d& default_axes) {
  const YamlMapReader map(node, source, "imus entry");
  map.rejectUnknownKeys({"index", "gyro", "accel", "axes"});
  ImuColumnSet imu;
  imu.imu_index = static_cast<int>(map.integer("index"));
  if (imu.imu_index < 0) map.fail(map.required("index"), "index must not be negative");
  imu.gyro = columnTripleFrom(map.required("gyro"), source);
  imu.accel = columnTripleFrom(map.required("accel"), source);
  imu.sensor_to_body = map.has("axes") ? axesFrom(map.required("axes"), source) : default_axes;
  return imu;
}

}  // namespace

ImuCsvOptions ImuCsvOptions::fromYaml(const YAML::Node& node, const std::string& source) {
  const YamlMapReader map(node, source, "IMU CSV options");
  map.rejectUnknownKeys({"file", "delimiter", "header", "column_count", "time_column", "time_unit", "time_offset_s", "gyro_unit",
                         "accel_unit", "standard_gravity", "axes", "imu_index", "gyro", "accel", "imus", "validation"});
  ImuCsvOptions options;
  options.file = map.text("file");
  const std::string delimiter = map.text("delimiter", "comma");
  if (delimiter == "comma") {
    options.delimiter = Delimiter::Comma;
  } else if (delimiter == "whitespace") {
    options.delimiter = Delimiter::Whitespace;
  } else {
    map.fail(map.required("delimiter"), "delimiter: unknown value '" + delimiter + "'", "use comma or whitespace");
  }
  options.has_header = map.flag("header", true);
  const std::int64_t column_count = map.integer("column_count", 0);
  if (column_count < 0 || column_count > 100000) map.fail(map.required("column_count"), "column_count out of range");
  options.column_count = static_cast<std::size_t>(column_count);
  if (map.has("time_column")) options.time_column = columnFrom(map.required("time_column"), source);
  options.time_unit = unitFrom(map, "time_unit", TimeUnit::Seconds, timeUnitFromName, "s, ms, us, ns");
  options.time_offset_s = map.number("time_offset_s", 0.0);
  options.gyro_unit = unitFrom(map, "gyro_unit", GyroUnit::RadPerSecond, gyroUnitFromName, "rad/s, deg/s, rad, deg");
  options.accel_unit = unitFrom(map, "accel_unit", AccelUnit::MetersPerSecond2, accelUnitFromName, "m/s^2, g, m/s");
  options.standard_gravity = map.number("standard_gravity", options.standard_gravity);
  if (options.standard_gravity <= 0.0) map.fail(map.required("standard_gravity"), "standard_gravity must be positive");
  const Eigen::Matrix3d axes = map.has("axes") ? axesFrom(map.required("axes"), source) : Eigen::Matrix3d::Identity();

  if (map.has("imus")) {
    for (const char* key : {"imu_index", "gyro", "accel"}) {
      if (map.has(key)) {
        map.fail(map.required(key), std::string(key) + " cannot be combined with imus",
                 "list every IMU's columns under imus, or describe a single IMU with imu_index, gyro, accel");
      }
    }
    const YAML::Node imus = map.required("imus");
    if (!imus.IsSequence() || imus.size() == 0) map.fail(imus, "imus must be a non-empty list");
    options.imus.clear();
    std::set<int> indices;
    for (const auto& entry : imus) {
      options.imus.push_back(imuFrom(entry, source, axes));
      if (!indices.insert(options.imus.back().imu_index).second) {
        throw configErrorAt(source, entry, "IMU index " + std::to_string(options.imus.back().imu_index) +
                                               " appears twice");
      }
    }
  } else {
    ImuColumnSet& imu = options.imus.front();
    imu.imu_index = static_cast<int>(map.integer("imu_index", 0));
    if (imu.imu_index < 0) map.fail(map.required("imu_index"), "imu_index must not be negative");
    if (map.has("gyro")) imu.gyro = columnTripleFrom(map.required("gyro"), source);
    if (map.has("accel")) imu.accel = columnTripleFrom(map.required("accel"), source);
    imu.sensor_to_body = axes;
  }
  if (map.has("validation")) {
    options.validation = validationFromYaml(map.required("validation"), source, options.validation);
  }
  return options;
}

std::vector<ImuCsvOptions> loadImuCsvOptions(const std::filesystem::path& yaml_file) {
  const std::string source = yaml_file.string();
  const YAML::Node root = loadYamlFile(yaml_file);
  std::vector<ImuCsvOptions> all;
  if (root.IsSequence()) {
    for (const auto& entry : root) all.push_back(ImuCsvOptions::fromYaml(entry, source));
  } else {
    all.push_back(ImuCsvOptions::fromYaml(root, source));
  }
  for (auto& options : all) {
    if (options.file.is_relative()) options.file = yaml_file.parent_path() / options.file;
  }
  return all;
}

}  // namespace imanav::nav::io
