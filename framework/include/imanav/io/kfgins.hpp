#pragma once
// KF-GINS (i2Nav) text files (docs/data-formats.md, "KF-GINS"): the frame
// conventions, the IMU reader, the GNSS reader and the navigation result
// (navresult.nav) writer and reader.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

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

// The attitude KF-GINS writes: roll, pitch and heading (rad) of the FRD body
// w.r.t. NED, ZYX order, C_frd^ned = Rz(yaw) Ry(pitch) Rx(roll); pitch in
// [-pi/2, pi/2], roll in (-pi, pi], yaw in [0, 2 pi) as KF-GINS writes it.
struct KfGinsAttitude {
  double roll = 0.0;
  double pitch = 0.0;
  double yaw = 0.0;
};

// From imanav's q_nb (C_rfu^enu): C_frd^ned = M C_rfu^enu M with
// M = kfginsFrdToRfu(), which also maps ENU to NED and is its own inverse.
// At |pitch| = pi/2 roll and yaw are not separable: roll is set to 0.
KfGinsAttitude kfginsAttitude(const Eigen::Quaterniond& q_nb);
// Inverse of kfginsAttitude: imanav's q_nb (C_rfu^enu).
Eigen::Quaterniond quatFromKfginsAttitude(const KfGinsAttitude& attitude);

// Streams a KF-GINS IMU text file: 7 blank-separated columns
//   time (s of GPS week), dtheta x y z (rad), dvel x y z (m/s)
// with increments in the FRD body frame; yields rates in the imanav RFU body
// frame (docs/data-formats.md, "KF-GINS").
struct KfGinsImuOptions {
  // Nominal rate (KF-GINS 'imudatarate'): the interval of the first sample and
  // of the sample after an accepted gap; also the gap check's nominal interval.
  // 0: from the data (the first interval; the first sample only starts the increments).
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

class LineFile;

// Writes a KF-GINS IMU text file (KfGinsImuReader's layout): per sample
//   time (s of week, nine decimals: exact ns), dtheta x y z (rad), dvel x y z (m/s)
// with the increments in FRD, from an imanav sample (RFU rates, the means over
// the interval ending at its time) times its interval. Values in shortest
// round-trip form. Times must increase strictly; NaN or infinity is refused
// (DataError naming the file and the line that would have been written).
struct KfGinsImuWriterOptions {
  double epoch_s = 0.0;  // seconds of week of t = 0 (KfGinsImuOptions::epoch_s)
};

class KfGinsImuWriter {
 public:
  explicit KfGinsImuWriter(const std::filesystem::path& file, KfGinsImuWriterOptions options = {});
  ~KfGinsImuWriter();
  KfGinsImuWriter(const KfGinsImuWriter&) = delete;
  KfGinsImuWriter& operator=(const KfGinsImuWriter&) = delete;

  // sample: rates of the interval (sample.t - interval, sample.t]; interval > 0.
  void write(const nav::ImuMeasurement& sample, Timestamp interval);
  void close();
  std::size_t recordsWritten() const { return records_; }

 private:
  Timestamp epoch_;
  std::unique_ptr<LineFile> file_;
  std::string line_;
  std::size_t records_ = 0;
  Timestamp last_t_ = 0;
};

// Writes a KF-GINS GNSS text file (KfGinsGnssReader's layout): 7 columns
//   time (s of week), lat (deg), lon (deg), h (m), std n e d (m)
// or, with_velocity, the 13 columns with vel n e d and vel std n e d
// inserted as KfGinsGnssReader reads them. Same checks as KfGinsImuWriter.
struct KfGinsGnssWriterOptions {
  double epoch_s = 0.0;  // seconds of week of t = 0
  bool with_velocity = false;
};

class KfGinsGnssWriter {
 public:
  explicit KfGinsGnssWriter(const std::filesystem::path& file, KfGinsGnssWriterOptions options = {});
  ~KfGinsGnssWriter();
  KfGinsGnssWriter(const KfGinsGnssWriter&) = delete;
  KfGinsGnssWriter& operator=(const KfGinsGnssWriter&) = delete;

  void write(const nav::GnssMeasurement& fix);
  void close();
  std::size_t recordsWritten() const { return records_; }

 private:
  KfGinsGnssWriterOptions options_;
  Timestamp epoch_;
  std::unique_ptr<LineFile> file_;
  std::string line_;
  std::size_t records_ = 0;
  Timestamp last_t_ = 0;
};

// Writes a KF-GINS navigation result file (navresult.nav, KF-GINS'
// KF_GINS_Navresult.nav): per state one line of 11 blank-separated columns
//   GPS week, seconds of week, lat (deg), lon (deg), h (m), vel n e d (m/s),
//   roll pitch yaw (deg, kfginsAttitude)
// each written as KF-GINS does ("%-15.9f " per value), so the seconds of week
// are exact to 1 ns. Times must increase strictly; NaN or infinity is refused
// (DataError naming the file and the line that would have been written).
struct KfGinsNavWriterOptions {
  // Absolute GPS time (gps_time.hpp) of t = 0. The default 0 writes week 0
  // and t as the seconds of week (KF-GINS itself writes week 0).
  Timestamp epoch_gps = 0;
};

class KfGinsNavWriter {
 public:
  explicit KfGinsNavWriter(const std::filesystem::path& file, KfGinsNavWriterOptions options = {});
  ~KfGinsNavWriter();
  KfGinsNavWriter(const KfGinsNavWriter&) = delete;
  KfGinsNavWriter& operator=(const KfGinsNavWriter&) = delete;

  void write(const nav::NavState& state);
  // Flushes and closes; throws DataError when anything failed to reach the file.
  void close();
  std::size_t recordsWritten() const { return records_; }

 private:
  KfGinsNavWriterOptions options_;
  std::unique_ptr<LineFile> file_;
  std::string line_;
  std::size_t records_ = 0;
  Timestamp last_t_ = 0;
};

// Streams a KF-GINS navigation result file (KfGinsNavWriter's layout; also
// the reference files of the awesome-gins-datasets): 11 blank-separated
// columns. The week must be a whole number >= 0 and is not used: t is the
// seconds of week minus epoch_s, as for the IMU and GNSS files.
struct KfGinsNavOptions {
  double epoch_s = 0.0;  // file time (s of week) that becomes t = 0
  ValidationOptions validation = ValidationOptions::forImu();
};

class KfGinsNavReader {
 public:
  explicit KfGinsNavReader(const std::filesystem::path& file, KfGinsNavOptions options = {});

  std::optional<nav::NavState> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  nav::NavState decode(const Row& row) const;

  KfGinsNavOptions options_;
  Timestamp epoch_;
  TextTable table_;
};

}  // namespace imanav::io
