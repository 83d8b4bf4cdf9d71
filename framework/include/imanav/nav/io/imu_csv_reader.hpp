#pragma once
// Streams a user's IMU CSV file configured by ImuCsvOptions: units converted
// to rad/s and m/s^2 (increments divided by the sample interval), axes mapped
// to the body frame, time offset applied. A wide file yields one measurement
// per IMU per line, in the order of ImuCsvOptions::imus.
#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "imanav/nav/io/imu_csv_options.hpp"
#include "imanav/nav/io/imu_source.hpp"
#include "imanav/nav/io/text_table.hpp"

namespace imanav::nav::io {

class ImuCsvReader : public ImuSource {
 public:
  // Opens the file and resolves the columns; throws DataError for a missing
  // file or a column that the header does not name.
  explicit ImuCsvReader(ImuCsvOptions options);

  std::optional<ImuMeasurement> next() override;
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
  std::optional<double> sampleInterval(Timestamp t, Admission admission);

  ImuCsvOptions options_;
  TextTable table_;
  std::size_t time_field_ = 0;
  std::size_t highest_field_ = 0;
  Timestamp time_offset_ = 0;
  std::vector<ResolvedImu> imus_;
  std::vector<RawSample> raw_;
  std::deque<ImuMeasurement> pending_;
  std::optional<Timestamp> previous_t_;
  bool row_width_checked_ = false;
};

}  // namespace imanav::nav::io
