#include "imanav/io/validation.hpp"

#include <utility>

namespace imanav::io {

void ReadReport::warn(std::string message) {
  ++warning_count;
  if (warnings.size() < kMaxStoredWarnings) warnings.push_back(std::move(message));
}

void ReadReport::countSkipped(std::string message) {
  ++skipped;
  warn(std::move(message));
}

void ReadReport::countGap(std::string message) {
  ++gaps;
  warn(std::move(message));
}

void ReadReport::countRecords(Timestamp t, std::size_t count) {
  if (records == 0) first_t = t;
  last_t = t;
  records += count;
}

}  // namespace imanav::io
