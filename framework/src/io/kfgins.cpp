#include "imanav/io/kfgins.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "imanav/io/data_error.hpp"
#include "imanav/io/physical_bounds.hpp"
#include "imanav/io/text_table.hpp"

namespace imanav::io {

Eigen::Matrix3d kfginsFrdToRfu() {
  Eigen::Matrix3d m;
  m << 0.0, 1.0, 0.0,  //
      1.0, 0.0, 0.0,   //
      0.0, 0.0, -1.0;
  return m;
}

Eigen::Vector3d nedToEnu(const Eigen::Vector3d& ned) { return {ned.y(), ned.x(), -ned.z()}; }

ImuCsvOptions KfGinsImuReader::equivalentCsvOptions(const std::filesystem::path& file, const KfGinsImuOptions& options) {
  if (!(options.rate_hz >= 0.0)) throw DataError(file.string(), 0, 0, "KF-GINS IMU rate_hz must not be negative");
  ImuCsvOptions csv;
  csv.file = file;
  csv.delimiter = Delimiter::Whitespace;
  csv.has_header = false;
  csv.column_count = 7;
  csv.time_column = ColumnRef::byIndex(0);
  csv.time_unit = TimeUnit::Seconds;
  csv.time_offset_s = -options.epoch_s;
  csv.gyro_unit = GyroUnit::RadIncrement;
  csv.accel_unit = AccelUnit::MetersPerSecondIncrement;
  ImuColumnSet imu;
  imu.imu_index = options.imu_index;
  imu.sensor_to_body = kfginsFrdToRfu();
  csv.imus = {imu};
  csv.validation = options.validation;
  // rate_hz 0: the interval comes from the data (the first sample then only starts the increments).
  if (csv.validation.nominal_interval_s <= 0.0 && options.rate_hz > 0.0) csv.validation.nominal_interval_s = 1.0 / options.rate_hz;
  return csv;
}

KfGinsImuReader::KfGinsImuReader(const std::filesystem::path& file, KfGinsImuOptions options)
    : reader_(equivalentCsvOptions(file, options)) {}

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TableLayout kfginsLayout() {
  TableLayout layout;
  layout.delimiter = Delimiter::Whitespace;
  layout.has_header = false;
  return layout;
}

Eigen::Vector3d standardDeviations(const Row& row, std::size_t first) {
  Eigen::Vector3d sigma;
  for (std::size_t i = 0; i < 3; ++i) {
    sigma[static_cast<Eigen::Index>(i)] = row.numberWithin(first + i, bounds::kSigma, "standard deviation", "m or m/s");
    if (sigma[static_cast<Eigen::Index>(i)] < 0.0) throw row.fieldError(first + i, "standard deviation must not be negative");
  }
  return sigma;
}

Eigen::Vector3d velocity(const Row& row, std::size_t first) {
  return {row.numberWithin(first, bounds::kSpeed, "velocity", "m/s"),
          row.numberWithin(first + 1, bounds::kSpeed, "velocity", "m/s"),
          row.numberWithin(first + 2, bounds::kSpeed, "velocity", "m/s")};
}

}  // namespace

KfGinsGnssReader::KfGinsGnssReader(const std::filesystem::path& file, KfGinsGnssOptions options)
    : options_(std::move(options)), epoch_(fromSeconds(options_.epoch_s)), table_(file, kfginsLayout(), options_.validation) {}

nav::GnssMeasurement KfGinsGnssReader::decode(const Row& row) {
  if (row.size() != 7 && row.size() != 13) {
    throw row.lineError("a KF-GINS GNSS file has 7 or 13 columns, this one has " + std::to_string(row.size()),
                        "time lat lon h std_n std_e std_d, or time lat lon h vel_n vel_e vel_d std_n std_e std_d "
                        "vel_std_n vel_std_e vel_std_d");
  }
  nav::GnssMeasurement g;
  g.t = row.time(0, kNanosPerSecond) - epoch_;
  const double latitude_deg = row.number(1);
  if (std::abs(latitude_deg) > 90.0) throw row.fieldError(1, "latitude outside [-90, 90] deg");
  g.llh = Eigen::Vector3d(latitude_deg * kRadPerDeg, row.number(2) * kRadPerDeg,
                          row.numberWithin(3, bounds::kHeight, "height", "m"));
  g.valid = true;
  g.has_velocity = row.size() == 13;
  if (g.has_velocity) {
    g.vel_enu = nedToEnu(velocity(row, 4));
    g.pos_std_enu = nedToEnu(standardDeviations(row, 7)).cwiseAbs();
    g.vel_std_enu = nedToEnu(standardDeviations(row, 10)).cwiseAbs();
  } else {
    g.pos_std_enu = nedToEnu(standardDeviations(row, 4)).cwiseAbs();
  }
  return g;
}

std::optional<nav::GnssMeasurement> KfGinsGnssReader::next() {
  return nextCheckedRecord(
      table_,
      [this](const Row& row) { return decode(row); },
      [](const nav::GnssMeasurement& g) { return g.t; });
}

}  // namespace imanav::io
