#pragma once
// What a reader saw while reading one file: counts, time span and warnings.
#include <cstddef>
#include <string>
#include <vector>

#include "imanav/time.hpp"

namespace imanav::nav::io {

struct ReadReport {
  // Only the first kMaxStoredWarnings messages are kept; warning_count counts all.
  static constexpr std::size_t kMaxStoredWarnings = 100;

  std::size_t lines_read = 0;  // physical lines consumed so far (header, comments, blanks included)
  std::size_t records = 0;     // records handed out (a wide IMU file yields one per IMU per line)
  std::size_t skipped = 0;     // records dropped under Policy::Warn
  std::size_t gaps = 0;        // time gaps accepted under Policy::Warn
  Timestamp first_t = 0;       // time of the first record handed out (0 while records == 0)
  Timestamp last_t = 0;        // time of the last record handed out
  std::size_t warning_count = 0;
  std::vector<std::string> warnings;

  void warn(std::string message);
  void countSkipped(std::string message);
  void countGap(std::string message);
  void countRecords(Timestamp t, std::size_t count = 1);
};

}  // namespace imanav::nav::io
