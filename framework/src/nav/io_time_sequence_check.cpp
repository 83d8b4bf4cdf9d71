#include "imanav/nav/io/time_sequence_check.hpp"

#include "imanav/nav/io/number_format.hpp"

namespace imanav::nav::io {

TimeSequenceCheck::TimeSequenceCheck(const ValidationOptions& options)
    : options_(options), nominal_interval_(options.nominal_interval_s > 0.0 ? fromSeconds(options.nominal_interval_s) : 0) {}

Admission TimeSequenceCheck::admit(Timestamp t, const Row& row, std::size_t time_field, ReadReport& report) {
  if (!previous_) {
    previous_ = t;
    return Admission::Accepted;
  }
  const Timestamp interval = t - *previous_;
  if (interval <= 0) {
    const std::string message =
        interval == 0 ? "duplicate timestamp " + formatSeconds(t) + " s (same as the previous record)"
                      : "time goes backwards: " + formatSeconds(t) + " s after " + formatSeconds(*previous_) + " s";
    const DataError error = row.fieldError(time_field, message,
                                           "records must be sorted by strictly increasing time; set "
                                           "on_bad_record to warn to skip such records");
    if (options_.on_bad_record == Policy::Error) throw error;
    report.countSkipped(error.what());
    return Admission::Skipped;
  }
  previous_ = t;
  if (nominal_interval_ == 0) {
    nominal_interval_ = interval;
    return Admission::Accepted;
  }
  if (options_.max_gap_factor <= 0.0 ||
      static_cast<double>(interval) <= options_.max_gap_factor * static_cast<double>(nominal_interval_)) {
    return Admission::Accepted;
  }
  const DataError error = row.fieldError(
      time_field,
      "time gap of " + formatSeconds(interval) + " s before this record (nominal interval " +
          formatSeconds(nominal_interval_) + " s, limit " + formatDouble(options_.max_gap_factor) + " intervals)",
      "set on_gap to warn to accept gaps, or raise max_gap_factor");
  if (options_.on_gap == Policy::Error) throw error;
  report.countGap(error.what());
  return Admission::AcceptedAfterGap;
}

}  // namespace imanav::nav::io
