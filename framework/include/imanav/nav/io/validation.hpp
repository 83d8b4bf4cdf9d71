#pragma once
// Policies for suspicious data, shared by all readers (see docs/data-formats.md).
namespace imanav::nav::io {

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

}  // namespace imanav::nav::io
