#pragma once
// A user's recorded IMU CSV files (docs/data-formats.md, "IMU CSV"): units,
// axis mappings, the reading options and their YAML form, and the reader.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "imanav/base/config_node.hpp"
#include "imanav/io/fields.hpp"
#include "imanav/io/imu_stream.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/io/validation.hpp"

namespace imanav::io {

// Units of recorded IMU data and of time columns, with their configuration names.
enum class TimeUnit { Seconds, Milliseconds, Microseconds, Nanoseconds };  // "s" "ms" "us" "ns"
enum class GyroUnit { RadPerSecond, DegPerSecond, RadIncrement, DegIncrement };  // "rad/s" "deg/s" "rad" "deg"
enum class AccelUnit { MetersPerSecond2, StandardGravity, MetersPerSecondIncrement };  // "m/s^2" "g" "m/s"

std::int64_t nanosPerUnit(TimeUnit unit);
bool isIncrement(GyroUnit unit);
bool isIncrement(AccelUnit unit);

std::optional<TimeUnit> timeUnitFromName(std::string_view name);
std::optional<GyroUnit> gyroUnitFromName(std::string_view name);
std::optional<AccelUnit> accelUnitFromName(std::string_view name);  // "m/s2" is also accepted

// Sensor-to-body axis mappings: body = M * sensor. Written either as three
// signed axis names (body x, y, z in terms of sensor axes), e.g. {"x", "-y", "-z"},
// or as a full 3x3 matrix. Only proper rotations are accepted: a mapping
// that mirrors the frame (determinant -1) is almost always a sign mistake.
// Throws std::invalid_argument for an unknown name, a repeated axis or a mirror.
Eigen::Matrix3d axisMappingFromNames(const std::array<std::string_view, 3>& body_axes_in_sensor_axes);

// Empty when m is a rotation matrix (orthonormal within 1e-6, determinant +1),
// else what is wrong with it.
std::string rotationMatrixProblem(const Eigen::Matrix3d& m);

// How to read a user's recorded IMU CSV file: one file per IMU, or one wide
// file with several IMUs side by side (see docs/data-formats.md, "IMU CSV").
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

  // Reads the keys documented in docs/data-formats.md; ConfigError messages
  // name the node's SOURCE:LINE:COLUMN. `file` is kept as written.
  static ImuCsvOptions fromConfig(const ConfigNodePtr& node);
};

// Loads a YAML file holding one options map or a list of them (one per IMU
// file). Relative `file` paths are resolved against the YAML file's folder.
std::vector<ImuCsvOptions> loadImuCsvOptions(const std::filesystem::path& yaml_file);

// Streams a user's IMU CSV file configured by ImuCsvOptions: units converted
// to rad/s and m/s^2 (increments divided by the sample interval), axes mapped
// to the body frame, time offset applied. A wide file yields one measurement
// per IMU per line, in the order of ImuCsvOptions::imus.
class ImuCsvReader : public ImuSource {
 public:
  // Opens the file and resolves the columns; throws DataError for a missing
  // file or a column that the header does not name.
  explicit ImuCsvReader(ImuCsvOptions options);

  std::optional<nav::ImuMeasurement> next() override;
  const ReadReport& report() const override { return table_.report(); }

 private:
  struct ResolvedImu {
    int imu_index = 0;
    std::array<std::size_t, 3> gyro{};
    std::array<std::size_t, 3> accel{};
    Eigen::Matrix3d sensor_to_body = Eigen::Matrix3d::Identity();
  };
  struct RawSample {
    Eigen::Vector3d gyro;
    Eigen::Vector3d accel;
  };

  std::size_t resolve(const ColumnRef& column) const;
  void checkIndicesFitRow();
  bool readNextLine();
  // The current row's samples within physical_bounds.hpp (in SI); else rejected by the bad-record policy.
  bool plausible(const Row& row, double gyro_factor, double accel_factor);
  std::optional<double> sampleInterval(Timestamp t, Admission admission);

  ImuCsvOptions options_;
  TextTable table_;
  std::size_t time_field_ = 0;
  std::size_t highest_field_ = 0;
  Timestamp time_offset_ = 0;
  std::vector<ResolvedImu> imus_;
  std::vector<RawSample> raw_;
  std::deque<nav::ImuMeasurement> pending_;
  std::optional<Timestamp> previous_t_;
  bool row_width_checked_ = false;
};

}  // namespace imanav::io
