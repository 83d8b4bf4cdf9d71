#pragma once
// summary.json of a run: per pipeline the RMSE (and max, final) of the
// attitude, velocity, position and horizontal position errors, in SI units.
// Read back for `imanav report` and for aggregating several seeds.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace imanav {

struct PipelineSummary {
  std::map<std::string, double> values;  // e.g. "velocity_rmse" -> 1.27; null entries absent
};

struct RunSummary {
  std::map<std::string, PipelineSummary> pipelines;
};

// Throws std::runtime_error naming the file on a missing or malformed file.
RunSummary readRunSummary(const std::string& path);
std::string runSummaryJson(const RunSummary& s);

// Mean over runs of every value, with a "<key>_std" twin (sample standard
// deviation, 0 for one run). A value missing in some runs averages the others.
RunSummary aggregateRuns(const std::vector<RunSummary>& runs);

// The paper's Table 2 layout (rows: metrics; columns: pipelines), with the
// paper's published numbers beside ours where the paper has them.
std::string formatTable2(const RunSummary& s);

}  // namespace imanav
