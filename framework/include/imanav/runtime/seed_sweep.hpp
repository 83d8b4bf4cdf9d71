#pragma once
// Monte-Carlo sweeps over seeds: `imanav run --runs N` (seeds 1..N) and
// `--seeds A-B` (a shard) run the graph once per seed K with vars.seed = K
// into DIR/run_K; the mean summary of seeds A..B is read back from those
// folders in seed order, so a serial run, parallel workers and merged shards
// give the same bytes. `imanav report --merge` collects shards.
#include <string>
#include <vector>

#include "imanav/runtime/run_summary.hpp"

namespace imanav {

struct SeedRange {
  int first = 1;
  int last = 1;
  int count() const { return last - first + 1; }
};

// "A-B" or "A" with 1 <= A <= B; throws std::invalid_argument saying the form.
SeedRange parseSeedRange(const std::string& text);
std::string formatSeedRange(const SeedRange& r);  // "A-B", or "A" for one seed

// The folder of seed K inside a sweep's output folder: "run_K".
std::string seedRunFolder(int seed);
// The mean summary's file: "summary.json" for `--runs` and merges,
// "summary-A-B.json" for a shard (shards may share one output folder).
std::string sweepSummaryName(const SeedRange& r, bool shard);

// What identifies a sweep's configuration: a hash (FNV-1a, 64 bits, hex) of
// the resolved graph (graph.resolved.yaml) with vars.seed set to 0, so every
// seed and every shard of one configuration give the same hash.
std::string sweepConfigHash(const std::string& graph_file, std::vector<std::string> overrides);

// The mean (aggregateRuns) of DIR/run_K/summary.json for K in r, in seed
// order, with its sweep record. Throws naming a missing or malformed file.
RunSummary aggregateSeeds(const std::string& dir, const SeedRange& r, const std::string& config_hash);

// The mean summary of the seeds in the sweep folders `dirs` (each with
// summary.json of `--runs` or summary-A-B.json files of `--seeds`), equal to
// one sweep of all of them. Throws std::runtime_error when a folder has no
// sweep summary, configurations differ, a seed is in two shards, seeds are
// missing between the first and the last, or a seed's summary is missing.
RunSummary mergeSweeps(const std::vector<std::string>& dirs);

}  // namespace imanav
