#include "imanav/runtime/seed_sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>

#include "imanav/runtime/graph_spec.hpp"

namespace imanav {

namespace fs = std::filesystem;

namespace {

bool parseSeed(const std::string& text, int& out) {
  if (text.empty() || text.size() > 9) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return r.ec == std::errc() && out >= 1;
}

// A sweep summary found in a folder: its file and record.
struct SweepFile {
  fs::path file;
  SweepRecord record;
};

std::vector<SweepFile> sweepFiles(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + " is not a folder");
  std::vector<fs::path> candidates;
  const std::regex shard(R"(summary-[0-9]+-[0-9]+\.json)");
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name == "summary.json" || std::regex_match(name, shard)) candidates.push_back(entry.path());
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<SweepFile> out;
  for (const auto& file : candidates) {
    const RunSummary s = readRunSummary(file.string());
    if (!s.sweep) continue;
    if (s.sweep->first_seed < 1 || s.sweep->last_seed < s.sweep->first_seed) {
      throw std::runtime_error(file.string() + ": sweep record with seeds " + std::to_string(s.sweep->first_seed) + " to " +
                               std::to_string(s.sweep->last_seed) + " (expected 1 <= first_seed <= last_seed)");
    }
    out.push_back({file, *s.sweep});
  }
  if (out.empty()) {
    throw std::runtime_error(dir.string() + " holds no seed sweep summary (summary.json of `imanav run --runs N` or " +
                             "summary-A-B.json of `imanav run --seeds A-B`, each with a \"sweep\" record)");
  }
  return out;
}

// The mean of every seed's DIR/run_K/summary.json, in seed order, with the
// sweep record of the seeds' range (contiguous: the callers ensure it).
RunSummary meanOfSeeds(const std::map<int, fs::path>& sweep_dirs, const std::string& config_hash) {
  std::vector<RunSummary> runs;
  runs.reserve(sweep_dirs.size());
  for (const auto& [k, dir] : sweep_dirs) {
    const fs::path path = dir / seedRunFolder(k) / "summary.json";
    if (!fs::exists(path)) {
      throw std::runtime_error(path.string() + " is missing (seed " + std::to_string(k) +
                               "): a seed sweep needs a metrics node and every seed's folder");
    }
    runs.push_back(readRunSummary(path.string()));
  }
  RunSummary mean = aggregateRuns(runs);
  mean.sweep = SweepRecord{config_hash, sweep_dirs.begin()->first, sweep_dirs.rbegin()->first};
  return mean;
}

}  // namespace

SeedRange parseSeedRange(const std::string& text) {
  SeedRange r;
  const auto dash = text.find('-');
  const bool ok = dash == std::string::npos
                      ? parseSeed(text, r.first) && parseSeed(text, r.last)
                      : parseSeed(text.substr(0, dash), r.first) && parseSeed(text.substr(dash + 1), r.last);
  if (!ok || r.last < r.first) {
    throw std::invalid_argument("seeds '" + text + "': expected A-B or A, whole numbers with 1 <= A <= B (e.g. 1-10 or 7)");
  }
  return r;
}

std::string formatSeedRange(const SeedRange& r) {
  return r.first == r.last ? std::to_string(r.first) : std::to_string(r.first) + "-" + std::to_string(r.last);
}

std::string seedRunFolder(int seed) { return "run_" + std::to_string(seed); }

std::string sweepSummaryName(const SeedRange& r, bool shard) {
  return shard ? "summary-" + std::to_string(r.first) + "-" + std::to_string(r.last) + ".json" : "summary.json";
}

std::string sweepConfigHash(const std::string& graph_file, std::vector<std::string> overrides) {
  overrides.push_back("vars.seed=0");
  const std::string text = loadGraphSpec(graph_file, overrides).root->toYaml();
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

RunSummary aggregateSeeds(const std::string& dir, const SeedRange& r, const std::string& config_hash) {
  std::map<int, fs::path> folders;
  for (int k = r.first; k <= r.last; ++k) folders.emplace(k, dir);
  return meanOfSeeds(folders, config_hash);
}

RunSummary mergeSweeps(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw std::runtime_error("nothing to merge: name the sweep folders");
  std::map<int, fs::path> owner;  // seed -> the summary file that covers it
  std::string hash;
  fs::path hash_file;
  for (const auto& dir : dirs) {
    for (const SweepFile& f : sweepFiles(dir)) {
      if (hash.empty()) {
        hash = f.record.config_hash;
        hash_file = f.file;
      } else if (f.record.config_hash != hash) {
        throw std::runtime_error("configurations differ: " + hash_file.string() + " has config_hash " + hash + ", " +
                                 f.file.string() + " has " + f.record.config_hash +
                                 " (run every shard with the same graph file and --set values; compare the shards' "
                                 "run_K/graph.resolved.yaml)");
      }
      for (int k = f.record.first_seed; k <= f.record.last_seed; ++k) {
        const auto [it, fresh] = owner.emplace(k, f.file);
        if (!fresh) {
          throw std::runtime_error("seed " + std::to_string(k) + " is in two shards: " + it->second.string() + " and " +
                                   f.file.string());
        }
      }
    }
  }
  const int first = owner.begin()->first, last = owner.rbegin()->first;
  std::string missing;
  int count = 0;
  for (int k = first; k <= last; ++k) {
    if (owner.count(k)) continue;
    int end = k;
    while (end + 1 <= last && !owner.count(end + 1)) ++end;
    missing += (missing.empty() ? "" : ", ") + formatSeedRange({k, end});
    count += end - k + 1;
    k = end;
  }
  if (!missing.empty()) {
    throw std::runtime_error("seed" + std::string(count > 1 ? "s " : " ") + missing + " of " + formatSeedRange({first, last}) +
                             " missing: no shard among the folders covers " + (count > 1 ? "them" : "it"));
  }
  std::map<int, fs::path> folders;
  for (const auto& [k, file] : owner) folders.emplace(k, file.parent_path());
  return meanOfSeeds(folders, hash);
}

}  // namespace imanav
