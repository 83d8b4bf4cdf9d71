#pragma once
// Checks that record times increase strictly and flags gaps longer than
// ValidationOptions::max_gap_factor nominal intervals, applying the policies.
#include <cstddef>
#include <optional>

#include "imanav/nav/io/read_report.hpp"
#include "imanav/nav/io/row.hpp"
#include "imanav/nav/io/validation.hpp"
#include "imanav/time.hpp"

namespace imanav::nav::io {

enum class Admission {
  Accepted,
  AcceptedAfterGap,  // a gap precedes this record (Policy::Warn), already counted
  Skipped,           // time did not increase (Policy::Warn), already counted
};

class TimeSequenceCheck {
 public:
  explicit TimeSequenceCheck(const ValidationOptions& options);

  // t is the record time of row, read from field time_field. Throws DataError
  // under Policy::Error; otherwise records the anomaly in report.
  Admission admit(Timestamp t, const Row& row, std::size_t time_field, ReadReport& report);

  // The configured nominal interval, else the first interval seen (0 before that).
  Timestamp nominalInterval() const { return nominal_interval_; }
  std::optional<Timestamp> previous() const { return previous_; }

 private:
  ValidationOptions options_;
  Timestamp nominal_interval_ = 0;
  std::optional<Timestamp> previous_;
};

}  // namespace imanav::nav::io
