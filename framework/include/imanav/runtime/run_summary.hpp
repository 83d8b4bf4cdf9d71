#pragma once
// summary.json of a run: per pipeline the RMSE (and max, final) of the
// attitude, velocity, position and horizontal position errors, in SI units.
// Read back for `imanav report` and for aggregating several seeds; the
// summary of a seed sweep (`imanav run --runs/--seeds`, `imanav report
// --merge`) also names the seeds it covers and the configuration's hash.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace imanav {

struct PipelineSummary {
  std::map<std::string, double> values;  // e.g. "velocity_rmse" -> 1.27; null entries absent
};

// Which runs a mean summary covers: seeds first_seed..last_seed of the graph
// whose resolved configuration (seed aside) hashes to config_hash.
struct SweepRecord {
  std::string config_hash;
  int first_seed = 0;
  int last_seed = 0;
};

struct RunSummary {
  std::map<std::string, PipelineSummary> pipelines;
  std::optional<SweepRecord> sweep;  // written after "pipelines" as "sweep": {...}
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
