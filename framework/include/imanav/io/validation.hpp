#pragma once
// What the readers do with suspicious data (the policies) and what they report
// about each file they read (see docs/data-formats.md).
#include <cstddef>
#include <string>
#include <vector>

#include "imanav/base/config_reader.hpp"
#include "imanav/time.hpp"

namespace imanav::io {

// Policies for suspicious data, shared by all readers (see docs/data-formats.md).
enum class Policy {
  Error,  // throw DataError at the offending line
  Warn,   // keep going: a bad record is skipped, a gap is accepted; both are counted
          // in ReadReport and described in ReadReport::warnings
};

struct ValidationOptions {
  // A gap is an interval longer than max_gap_factor times the nominal interval.
  // Zero or negative disables the gap check.
  double max_gap_factor = 10.0;
  // Expected sample interval in seconds; 0 takes the first interval of the file.
  double nominal_interval_s = 0.0;
  // Non-numeric, NaN/inf, out-of-range or wrong-column-count records, and
  // records whose time does not increase strictly.
  Policy on_bad_record = Policy::Error;
  Policy on_gap = Policy::Error;

  // Defaults for IMU and truth streams: every anomaly is an error.
  static ValidationOptions forImu() { return {}; }
  // Defaults for GNSS streams: outages are normal, so gaps are only counted.
  static ValidationOptions forGnss() {
    ValidationOptions options;
    options.on_gap = Policy::Warn;
    return options;
  }
};

// ValidationOptions from a YAML map:
//   { max_gap_factor: 10, nominal_interval_s: 0.005, on_bad_record: error|warn, on_gap: error|warn }
// Keys left out keep their value from defaults. Throws ConfigError.
ValidationOptions validationFrom(const ConfigMap& map, ValidationOptions defaults);

// What a reader saw while reading one file: counts, time span and warnings.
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

}  // namespace imanav::io
