#pragma once
// IMU measurements streamed one at a time in time order: the source interface
// and the merger of several sources into one stream.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "imanav/io/validation.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::io {

// Anything that hands out IMU measurements one at a time, in time order.
class ImuSource {
 public:
  virtual ~ImuSource() = default;
  // The next measurement, or std::nullopt at the end. Throws DataError.
  virtual std::optional<nav::ImuMeasurement> next() = 0;
  virtual const ReadReport& report() const = 0;
};

// Merges several IMU sources (one file per IMU) into one stream ordered by
// time, ties broken by imu_index, holding only one pending record per source.
class ImuStreamMerger {
 public:
  explicit ImuStreamMerger(std::vector<std::unique_ptr<ImuSource>> sources);

  std::optional<nav::ImuMeasurement> next();

  std::size_t sourceCount() const { return sources_.size(); }
  const ImuSource& source(std::size_t i) const { return *sources_.at(i); }

 private:
  std::vector<std::unique_ptr<ImuSource>> sources_;
  std::vector<std::optional<nav::ImuMeasurement>> pending_;
  bool primed_ = false;
};

}  // namespace imanav::io
