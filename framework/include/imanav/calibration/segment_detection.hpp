#pragma once
// Static positions and the rotations between them found in a calibration
// session without `segments:` (docs/calibration.md, "Segments found by the
// tool"). A sample is static when, in the sliding window centred on it, the
// spread (standard deviation about the window mean, all three axes) of every
// IMU's gyroscope and accelerometer stays below a multiple of that sensor's
// white-noise sigma. The spread about the window mean ignores the bias and its
// drift; the noise sigma comes from first differences (robust to motion,
// taken as a low quantile over the recording). The union of consecutive quiet
// windows, common to all IMUs, trimmed by a margin and at least min_static
// long, is a position; the gaps between consecutive positions are the rotations.
#include <string>
#include <vector>

#include "imanav/calibration/session.hpp"

namespace imanav::calibration {

struct DetectedSegments {
  std::vector<SessionSegment> segments;  // static / rotation, in time order
  int positions = 0, rotations = 0;
  double shortest = 0.0, longest = 0.0;  // static positions [s]
  std::string summary;                   // one line for the log, with the thresholds
};

// Throws CalibrationError when a detection parameter is not positive.
DetectedSegments detectSegments(const CalibrationSession& session);

}  // namespace imanav::calibration
