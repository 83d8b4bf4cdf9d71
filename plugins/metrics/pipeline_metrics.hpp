#pragma once
// Error statistics and the optional error time series of one pipeline.
#include <cstdio>
#include <string>

#include "imanav/nav/nav_error.hpp"

namespace imanav::metrics {

class PipelineMetrics {
 public:
  PipelineMetrics(std::string name, const std::string& series_path);
  ~PipelineMetrics();
  PipelineMetrics(const PipelineMetrics&) = delete;
  PipelineMetrics& operator=(const PipelineMetrics&) = delete;

  // Without attitude or velocity (in the solution or the reference) that
  // channel is not scored and its series columns are NaN.
  void add(Timestamp t, const nav::NavError& e, bool has_attitude, bool has_velocity = true);
  void countUnmatched() { ++unmatched_; }
  void countDegraded() { ++degraded_; }
  // The GNSS decision flags of a solution (messages.hpp NavFlags).
  void countGnss(Timestamp t, std::uint32_t flags);
  // The pipeline's entry of summary.json (a JSON object).
  std::string json() const;
  const nav::NavErrorStats& stats() const { return stats_; }
  void close();

 private:
  std::string name_;
  std::FILE* series_ = nullptr;
  nav::NavErrorStats stats_;
  std::uint64_t unmatched_ = 0;
  std::uint64_t degraded_ = 0;
  std::uint64_t gnss_aided_ = 0, gnss_rejected_ = 0, gnss_reopened_ = 0, gnss_before_armed_ = 0;
  Timestamp first_rejected_ = -1;
};

}  // namespace imanav::metrics
