#pragma once
// Anything that hands out IMU measurements one at a time, in time order.
#include <optional>

#include "imanav/nav/io/read_report.hpp"
#include "imanav/nav/types.hpp"

namespace imanav::nav::io {

class ImuSource {
 public:
  virtual ~ImuSource() = default;
  // The next measurement, or std::nullopt at the end. Throws DataError.
  virtual std::optional<ImuMeasurement> next() = 0;
  virtual const ReadReport& report() const = 0;
};

}  // namespace imanav::nav::io
