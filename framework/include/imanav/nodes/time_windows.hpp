#pragma once
// Node SDK: time windows from a node's parameters, in one of two forms or
// both (docs/sources.md, "gnss_outage"):
//   windows: [100, 130, 250, 280]             flat start, end pairs [s]
//   window_start: 60, window_length: 15, window_period: 60, window_count: 10
//                                             a periodic series [s]
// The gnss_outage node drops the fixes in [start, end); the metrics node
// scores the solutions in [start, end] (the epoch the fixes return included).
#include <vector>

#include "imanav/runtime/node.hpp"
#include "imanav/time.hpp"

namespace imanav::nodes {

struct TimeWindow {
  Timestamp start = 0;
  Timestamp end = 0;
};

// Declares windows, window_start, window_length, window_period, window_count.
void declareTimeWindowParams(ParamSchema& s, const std::string& what);

// Both forms, sorted by start; ConfigError at the parameter when malformed.
std::vector<TimeWindow> timeWindows(const NodeContext& ctx);

}  // namespace imanav::nodes
