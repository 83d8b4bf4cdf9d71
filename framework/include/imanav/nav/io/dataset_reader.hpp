#pragma once
// Reading a whole imanav dataset folder, or streaming its IMU files merged.
#include <filesystem>

#include "imanav/nav/io/dataset.hpp"
#include "imanav/nav/io/imu_stream_merger.hpp"
#include "imanav/nav/io/validation.hpp"

namespace imanav::nav::io {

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

}  // namespace imanav::nav::io
