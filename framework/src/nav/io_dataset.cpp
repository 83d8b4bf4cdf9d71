#include "imanav/nav/io/dataset.hpp"

#include <string>

namespace imanav::nav::io {

std::filesystem::path datasetImuFile(const std::filesystem::path& folder, int imu_index) {
  return folder / ("imu_" + std::to_string(imu_index) + ".csv");
}

std::filesystem::path datasetGnssFile(const std::filesystem::path& folder) { return folder / "gnss.csv"; }

std::filesystem::path datasetTruthFile(const std::filesystem::path& folder) { return folder / "truth.csv"; }

std::filesystem::path datasetMetaFile(const std::filesystem::path& folder) { return folder / "meta.yaml"; }

}  // namespace imanav::nav::io
