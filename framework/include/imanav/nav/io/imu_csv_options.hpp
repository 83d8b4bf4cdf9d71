#pragma once
// How to read a user's recorded IMU CSV file: one file per IMU, or one wide
// file with several IMUs side by side (see docs/data-formats.md, "IMU CSV").
#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "imanav/nav/io/fields.hpp"
#include "imanav/nav/io/imu_units.hpp"
#include "imanav/nav/io/validation.hpp"

namespace imanav::nav::io {

// A column chosen by header name (name non-empty) or by 0-based index.
struct ColumnRef {
  std::string name;
  int index = -1;

  static ColumnRef byName(std::string name) { return {std::move(name), -1}; }
  static ColumnRef byIndex(int index) { return {{}, index}; }
};

// The columns of one IMU and how its sensor axes map to the body frame.
struct ImuColumnSet {
  int imu_index = 0;
  std::array<ColumnRef, 3> gyro{ColumnRef::byIndex(1), ColumnRef::byIndex(2), ColumnRef::byIndex(3)};
  std::array<ColumnRef, 3> accel{ColumnRef::byIndex(4), ColumnRef::byIndex(5), ColumnRef::byIndex(6)};
  Eigen::Matrix3d sensor_to_body = Eigen::Matrix3d::Identity();  // body = M * sensor
};

struct ImuCsvOptions {
  std::filesystem::path file;
  Delimiter delimiter = Delimiter::Comma;
  bool has_header = true;
  // Required fields per row; 0 takes the header's count, or without a header
  // the first data row's count.
  std::size_t column_count = 0;
  ColumnRef time_column = ColumnRef::byIndex(0);
  TimeUnit time_unit = TimeUnit::Seconds;
  double time_offset_s = 0.0;  // added to every file time
  GyroUnit gyro_unit = GyroUnit::RadPerSecond;
  AccelUnit accel_unit = AccelUnit::MetersPerSecond2;
  double standard_gravity = 9.80665;  // m/s^2 per g, for AccelUnit::StandardGravity
  // Default: one IMU, index 0, columns t,gx,gy,gz,ax,ay,az.
  std::vector<ImuColumnSet> imus{ImuColumnSet{}};
  // For increment units, validation.nominal_interval_s (when set) also gives
  // the interval of the first sample, which is otherwise skipped.
  ValidationOptions validation = ValidationOptions::forImu();

  // Reads the keys documented in docs/data-formats.md; source names the YAML
  // file in ConfigError messages (SOURCE:LINE:COLUMN). `file` is kept as written.
  static ImuCsvOptions fromYaml(const YAML::Node& node, const std::string& source = "<yaml>");
};

// Loads a YAML file holding one options map or a list of them (one per IMU
// file). Relative `file` paths are resolved against the YAML file's folder.
std::vector<ImuCsvOptions> loadImuCsvOptions(const std::filesystem::path& yaml_file);

}  // namespace imanav::nav::io
