#pragma once
// Streams one imu_k.csv of an imanav dataset.
#include <filesystem>
#include <optional>

#include "imanav/nav/io/imu_source.hpp"
#include "imanav/nav/io/text_table.hpp"
#include "imanav/nav/io/validation.hpp"

namespace imanav::nav::io {

class DatasetImuFileReader : public ImuSource {
 public:
  DatasetImuFileReader(const std::filesystem::path& file, int imu_index,
                       ValidationOptions validation = ValidationOptions::forImu());

  std::optional<ImuMeasurement> next() override;
  const ReadReport& report() const override { return table_.report(); }

 private:
  TextTable table_;
  int imu_index_;
};

}  // namespace imanav::nav::io
