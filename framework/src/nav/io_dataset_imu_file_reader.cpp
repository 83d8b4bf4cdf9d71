#include "imanav/nav/io/dataset_imu_file_reader.hpp"

#include "imanav/nav/io/dataset_columns.hpp"
#include "imanav/nav/io/next_checked_record.hpp"

namespace imanav::nav::io {

DatasetImuFileReader::DatasetImuFileReader(const std::filesystem::path& file, int imu_index,
                                           ValidationOptions validation)
    : table_(file, TableLayout{}, validation), imu_index_(imu_index) {
  requireDatasetHeader(table_, kDatasetImuHeader, "IMU");
}

std::optional<ImuMeasurement> DatasetImuFileReader::next() {
  return nextCheckedRecord(
      table_,
      [this](const Row& row) {
        ImuMeasurement m;
        m.t = row.time(0, kNanosPerSecond);
        m.imu_index = imu_index_;
        for (int i = 0; i < 3; ++i) {
          m.gyro[i] = row.number(1 + static_cast<std::size_t>(i));
          m.accel[i] = row.number(4 + static_cast<std::size_t>(i));
        }
        return m;
      },
      [](const ImuMeasurement& m) { return m.t; });
}

}  // namespace imanav::nav::io
