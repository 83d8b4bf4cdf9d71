#pragma once
// The imanav dataset: a folder with imu_0.csv ... imu_{N-1}.csv, gnss.csv,
// truth.csv and meta.yaml (format specification: docs/data-formats.md), its
// file readers, the whole-folder reader and the writer.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/io/csv_record_writer.hpp"
#include "imanav/io/imu_stream.hpp"
#include "imanav/io/text_table.hpp"
#include "imanav/io/validation.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::io {

inline constexpr const char* kDatasetFormatName = "imanav-dataset";
inline constexpr int kDatasetFormatVersion = 1;

// Where one IMU of the array sits in the body frame.
struct ImuMount {
  Eigen::Vector3d position_b = Eigen::Vector3d::Zero();            // m, body frame
  Eigen::Quaterniond q_bs = Eigen::Quaterniond::Identity();         // C_s^b: sensor -> body
};

struct DatasetMeta {
  int imu_count = 1;
  double imu_rate_hz = 0.0;   // nominal; 0 = unknown
  double gnss_rate_hz = 0.0;  // nominal; 0 = unknown
  std::string description;
  std::vector<ImuMount> imu_mounts;  // empty, or one per IMU
};

struct Dataset {
  DatasetMeta meta;
  std::vector<std::vector<nav::ImuMeasurement>> imu;  // imu[k] from imu_k.csv
  std::vector<nav::GnssMeasurement> gnss;
  std::vector<nav::TruthSample> truth;
};

std::filesystem::path datasetImuFile(const std::filesystem::path& folder, int imu_index);
std::filesystem::path datasetGnssFile(const std::filesystem::path& folder);
std::filesystem::path datasetTruthFile(const std::filesystem::path& folder);
std::filesystem::path datasetMetaFile(const std::filesystem::path& folder);

// The exact header lines of the imanav dataset CSV files. Writers emit them,
// readers require them verbatim.
inline constexpr const char* kDatasetImuHeader =
    "t_s,gyro_x_rad_s,gyro_y_rad_s,gyro_z_rad_s,accel_x_m_s2,accel_y_m_s2,accel_z_m_s2";

inline constexpr const char* kDatasetGnssHeader =
    "t_s,lat_rad,lon_rad,height_m,vel_e_m_s,vel_n_m_s,vel_u_m_s,"
    "pos_std_e_m,pos_std_n_m,pos_std_u_m,vel_std_e_m_s,vel_std_n_m_s,vel_std_u_m_s,valid,has_velocity";

inline constexpr const char* kDatasetTruthHeader =
    "t_s,q_nb_w,q_nb_x,q_nb_y,q_nb_z,vel_e_m_s,vel_n_m_s,vel_u_m_s,lat_rad,lon_rad,height_m,"
    "f_b_x_m_s2,f_b_y_m_s2,f_b_z_m_s2,w_ib_b_x_rad_s,w_ib_b_y_rad_s,w_ib_b_z_rad_s";

// Throws DataError at the header line unless the table's header is exactly expected.
void requireDatasetHeader(const TextTable& table, std::string_view expected, std::string_view file_kind);

// meta.yaml of an imanav dataset.
// Doubles are written with full round-trip precision. Throws DataError when
// the file cannot be written.
void writeDatasetMeta(const std::filesystem::path& file, const DatasetMeta& meta);

// Throws DataError for a missing file and ConfigError (FILE:LINE:COLUMN) for
// bad YAML or bad values.
DatasetMeta readDatasetMeta(const std::filesystem::path& file);

// Streams one imu_k.csv of an imanav dataset.
class DatasetImuFileReader : public ImuSource {
 public:
  DatasetImuFileReader(const std::filesystem::path& file, int imu_index,
                       ValidationOptions validation = ValidationOptions::forImu());

  std::optional<nav::ImuMeasurement> next() override;
  const ReadReport& report() const override { return table_.report(); }

 private:
  TextTable table_;
  int imu_index_;
};

// Streams gnss.csv of an imanav dataset. A header-only file is valid (no GNSS).
class DatasetGnssFileReader {
 public:
  explicit DatasetGnssFileReader(const std::filesystem::path& file,
                                 ValidationOptions validation = ValidationOptions::forGnss());

  std::optional<nav::GnssMeasurement> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  TextTable table_;
};

// Streams truth.csv of an imanav dataset. A header-only file is valid (no truth).
class DatasetTruthFileReader {
 public:
  explicit DatasetTruthFileReader(const std::filesystem::path& file,
                                  ValidationOptions validation = ValidationOptions::forImu());

  std::optional<nav::TruthSample> next();
  const ReadReport& report() const { return table_.report(); }

 private:
  TextTable table_;
};

// Reading a whole imanav dataset folder, or streaming its IMU files merged.
// Nominal intervals left at 0 are taken from meta.yaml's rates when those are set.
struct DatasetReadOptions {
  ValidationOptions imu = ValidationOptions::forImu();
  ValidationOptions gnss = ValidationOptions::forGnss();
  ValidationOptions truth = ValidationOptions::forImu();
};

// All IMU files of the folder as one time-ordered stream (a few records in memory).
ImuStreamMerger openDatasetImuStream(const std::filesystem::path& folder, const DatasetMeta& meta,
                                     const DatasetReadOptions& options = {});

// Loads everything; throws DataError / ConfigError naming the bad file and line.
Dataset readDataset(const std::filesystem::path& folder, const DatasetReadOptions& options = {});

// Writes an imanav dataset folder record by record (see docs/data-formats.md).
class DatasetWriter {
 public:
  // Creates the folder if needed, writes meta.yaml and the header line of
  // imu_0.csv ... imu_{N-1}.csv, gnss.csv and truth.csv.
  DatasetWriter(const std::filesystem::path& folder, const DatasetMeta& meta);

  // Each file's records must come in strictly increasing time; NaN/inf values
  // are refused. Both give a DataError naming the file and line.
  void write(const nav::ImuMeasurement& measurement);  // into imu_{imu_index}.csv
  void write(const nav::GnssMeasurement& measurement);
  void write(const nav::TruthSample& sample);

  // Flushes and closes every file; throws DataError if a write failed.
  void close();

 private:
  std::filesystem::path folder_;
  std::vector<CsvRecordWriter> imu_;
  CsvRecordWriter gnss_;
  CsvRecordWriter truth_;
};

// Writes a whole dataset at once.
void writeDataset(const std::filesystem::path& folder, const Dataset& dataset);

}  // namespace imanav::io
