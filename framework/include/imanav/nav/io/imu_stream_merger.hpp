#pragma once
// Merges several IMU sources (one file per IMU) into one stream ordered by
// time, ties broken by imu_index, holding only one pending record per source.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "imanav/nav/io/imu_source.hpp"

namespace imanav::nav::io {

class ImuStreamMerger {
 public:
  explicit ImuStreamMerger(std::vector<std::unique_ptr<ImuSource>> sources);

  std::optional<ImuMeasurement> next();

  std::size_t sourceCount() const { return sources_.size(); }
  const ImuSource& source(std::size_t i) const { return *sources_.at(i); }

 private:
  std::vector<std::unique_ptr<ImuSource>> sources_;
  std::vector<std::optional<ImuMeasurement>> pending_;
  bool primed_ = false;
};

}  // namespace imanav::nav::io
