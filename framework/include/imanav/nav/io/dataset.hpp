#pragma once
// The imanav dataset: a folder with imu_0.csv ... imu_{N-1}.csv, gnss.csv,
// truth.csv and meta.yaml (format specification: docs/data-formats.md).
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "imanav/nav/types.hpp"

namespace imanav::nav::io {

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
  std::vector<std::vector<ImuMeasurement>> imu;  // imu[k] from imu_k.csv
  std::vector<GnssMeasurement> gnss;
  std::vector<TruthSample> truth;
};

std::filesystem::path datasetImuFile(const std::filesystem::path& folder, int imu_index);
std::filesystem::path datasetGnssFile(const std::filesystem::path& folder);
std::filesystem::path datasetTruthFile(const std::filesystem::path& folder);
std::filesystem::path datasetMetaFile(const std::filesystem::path& folder);

}  // namespace imanav::nav::io
