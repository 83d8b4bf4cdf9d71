#pragma once
// Streams a KF-GINS IMU text file: 7 blank-separated columns
//   time (s of GPS week), dtheta x y z (rad), dvel x y z (m/s)
// with increments in the FRD body frame; yields rates in the imanav RFU body
// frame (docs/data-formats.md, "KF-GINS").
#include <filesystem>
#include <optional>

#include "imanav/nav/io/imu_csv_reader.hpp"
#include "imanav/nav/io/imu_source.hpp"
#include "imanav/nav/io/validation.hpp"

namespace imanav::nav::io {

struct KfGinsImuOptions {
  // Nominal rate (KF-GINS 'imudatarate'): the interval of the first sample and
  // of the sample after an accepted gap; also the gap check's nominal interval.
  double rate_hz = 200.0;
  double epoch_s = 0.0;  // file time (s of week) that becomes t = 0
  int imu_index = 0;
  ValidationOptions validation = ValidationOptions::forImu();
};

class KfGinsImuReader : public ImuSource {
 public:
  explicit KfGinsImuReader(const std::filesystem::path& file, KfGinsImuOptions options = {});

  std::optional<ImuMeasurement> next() override { return reader_.next(); }
  const ReadReport& report() const override { return reader_.report(); }

  // The generic-reader configuration equivalent to these options.
  static ImuCsvOptions equivalentCsvOptions(const std::filesystem::path& file, const KfGinsImuOptions& options);

 private:
  ImuCsvReader reader_;
};

}  // namespace imanav::nav::io
