#pragma once
// KF-GINS (i2Nav) text files (docs/data-formats.md, "KF-GINS"): the frame
// conventions, the IMU reader and the GNSS reader.
#include <filesystem>
#include <optional>

#include <Eigen/Core>

#include "imanav/io/imu_csv.hpp"
#include "imanav/io/imu_stream.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/io/validation.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::io {

// Frame conventions of KF-GINS (i2Nav) versus imanav.
//   KF-GINS body frame: x forward, y right, z down (FRD); navigation frame NED.
//   imanav body frame:  x right, y forward, z up (RFU);   navigation frame ENU.
// C_frd^rfu: v_rfu = M * v_frd, i.e. (right, forward, up) = (y_frd, x_frd, -z_frd).
// A proper rotation (180 deg about the axis (1, 1, 0)/sqrt(2)).
Eigen::Matrix3d kfginsFrdToRfu();

// (north, east, down) -> (east, north, up); also maps NED standard deviations
// when applied to their absolute values.
Eigen::Vector3d nedToEnu(const Eigen::Vector3d& ned);

// Streams a KF-GINS IMU text file: 7 blank-separated columns
//   time (s of GPS week), dtheta x y z (rad), dvel x y z (m/s)
// with increments in the FRD body frame; yields rates in the imanav RFU body
// frame (docs/data-formats.md, "KF-GINS").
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

  std::optional<nav::ImuMeasurement> next() override { return reader_.next(); }
  const ReadReport& report() const override { return reader_.report(); }

  // The generic-reader configuration equivalent to these options.
  static ImuCsvOptions equivalentCsvOptions(const std::filesystem::path& file, const KfGinsImuOptions& options);

 private:
  ImuCsvReader reader_;
};

// Streams a KF-GINS GNSS text file, blank-separated:
//   7 columns:  time (s of week), lat (deg), lon (deg), h (m), std n e d (m)
//   13 columns: time, lat, lon, h, vel n e d (m/s), std n e d (m), vel std n e d (m/s)
// (docs/data-formats.md, "KF-GINS"). KF-GINS has no quality flag: all fixes are valid.
struct KfGinsGnssOptions {
  double epoch_s = 0.0;  // file time (s of week) that becomes t = 0
  ValidationOptions validation = ValidationOptions::forGnss();
};

class KfGinsGnssReader {
 public:
  explicit KfGinsGnssReader(const std::filesystem::path& file, KfGinsGnssOptions options = {});

  std::optional<nav::GnssMeasurement> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  nav::GnssMeasurement decode(const Row& row);

  KfGinsGnssOptions options_;
  Timestamp epoch_;
  TextTable table_;
};

}  // namespace imanav::io
