#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "imanav/base/atomic_file.hpp"
#include "imanav/runtime/run_summary.hpp"
#include "imanav/runtime/seed_sweep.hpp"

namespace imanav::cli {

namespace {

struct ReportArgs {
  std::string dir;
  std::vector<std::string> merge;  // --merge DIR...: shards of one seed sweep
  std::string out;
};

int printReport(const ReportArgs& a) {
  const auto path = std::filesystem::path(a.dir) / "summary.json";
  if (!std::filesystem::exists(path)) {
    std::cerr << "imanav report: " << path.string() << " does not exist (run a pipeline with a metrics node and --out)\n";
    return kExitFailure;
  }
  std::cout << formatTable2(readRunSummary(path.string()));
  return kExitOk;
}

// The shards' seeds averaged as one `imanav run --runs` of them all, into OUT/summary.json.
int mergeReport(const ReportArgs& a) {
  for (const auto& dir : a.merge) {
    std::error_code ec;
    if (std::filesystem::equivalent(dir, a.out, ec)) {
      std::cerr << "imanav report: --out " << a.out << " is one of the merged folders; choose another folder "
                << "(a summary.json among the shards would cover their seeds twice in a later merge)\n";
      return kExitConfigError;
    }
  }
  const RunSummary merged = mergeSweeps(a.merge);
  std::filesystem::create_directories(a.out);
  const auto path = std::filesystem::path(a.out) / "summary.json";
  writeFileAtomically(path, runSummaryJson(merged));
  const SeedRange seeds{merged.sweep->first_seed, merged.sweep->last_seed};
  std::cout << "merged " << a.merge.size() << " folder" << (a.merge.size() > 1 ? "s" : "") << " into " << path.string()
            << "\nmean over " << seeds.count() << " seeds (" << formatSeedRange(seeds) << "):\n"
            << formatTable2(merged);
  return kExitOk;
}

void addReportCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("report", "Print the paper's Table 2 layout for a run directory, or merge sweep shards");
  auto a = std::make_shared<ReportArgs>();
  auto* dir = cmd->add_option("run_dir", a->dir, "Directory written by `imanav run --out`");
  auto* merge = cmd->add_option("--merge", a->merge,
                                "Folders of `imanav run --seeds A-B` (or --runs) shards of one sweep: their seeds' mean "
                                "into --out DIR/summary.json, as one run of all seeds")
                    ->expected(1, -1)
                    ->excludes(dir);
  auto* out = cmd->add_option("--out", a->out, "With --merge: the folder for the merged summary.json (created)")->needs(merge);
  merge->needs(out);
  cmd->callback([&action, a] {
    if (a->merge.empty() && a->dir.empty()) throw CLI::RequiredError("run_dir or --merge DIR... --out DIR");
    action = [a] { return a->merge.empty() ? printReport(*a) : mergeReport(*a); };
  });
}

const CommandRegistration kRegistration{"report", addReportCommand};

}  // namespace

}  // namespace imanav::cli
