#include "imanav/nav/io/kfgins_imu_reader.hpp"

#include "imanav/nav/io/data_error.hpp"
#include "imanav/nav/io/kfgins_frames.hpp"

namespace imanav::nav::io {

ImuCsvOptions KfGinsImuReader::equivalentCsvOptions(const std::filesystem::path& file, const KfGinsImuOptions& options) {
  if (!(options.rate_hz > 0.0)) throw DataError(file.string(), 0, 0, "KF-GINS IMU rate_hz must be positive");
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
  if (csv.validation.nominal_interval_s <= 0.0) csv.validation.nominal_interval_s = 1.0 / options.rate_hz;
  return csv;
}

KfGinsImuReader::KfGinsImuReader(const std::filesystem::path& file, KfGinsImuOptions options)
    : reader_(equivalentCsvOptions(file, options)) {}

}  // namespace imanav::nav::io
