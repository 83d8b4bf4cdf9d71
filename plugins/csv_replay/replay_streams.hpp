#pragma once
// The streaming readers csv_replay uses, opened from its parameters: one
// time-ordered IMU stream (all IMU files merged), one GNSS stream, one truth
// stream. Each reader holds a few records; nothing is loaded whole.
#include <functional>
#include <memory>
#include <optional>

#include "imanav/io/imu_stream.hpp"
#include "imanav/nav/types.hpp"
#include "imanav/runtime/node.hpp"

namespace imanav::sources {

struct ReplayStreams {
  int imu_count = 0;
  std::unique_ptr<io::ImuStreamMerger> imu;                        // null: no IMU data
  std::function<std::optional<nav::GnssMeasurement>()> gnss;            // empty: no GNSS
  std::function<std::optional<nav::TruthSample>()> truth;               // empty: no truth
  bool truth_imu = true;       // the truth carries the ideal IMU sample (a dataset's truth.csv; a reference file does not)
  bool truth_attitude = true;  // the truth carries an attitude (an RTKLIB reference does not)
  bool truth_velocity = true;  // ... and a velocity (an RTKLIB .pos without velocity columns does not)
};

// Throws ConfigError located at the offending parameter, or the readers'
// DataError (FILE:LINE:COLUMN) for a bad file.
ReplayStreams openReplayStreams(const NodeContext& ctx);

}  // namespace imanav::sources
