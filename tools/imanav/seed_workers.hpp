#pragma once
// `imanav run --jobs J`: the seeds of a sweep as child processes of this
// executable (`imanav run ... --out DIR/run_K --set vars.seed=K`), at most J
// at a time. A process per seed keeps every seed's run exactly what it is
// alone (no state shared between seeds), hence byte-identical outputs.
#include <string>
#include <vector>

namespace imanav::cli {

struct SeedCommand {
  int seed = 0;
  std::vector<std::string> args;  // after the program name, e.g. {"run", "g.yaml", "--out", ...}
  std::string folder;             // its output folder, named when the seed fails
};

// Runs the commands, at most `jobs` at once. Each child's stdout and stderr
// go to a pipe; its output is printed as one block, every line prefixed
// "[seed K] ", in seed order (never interleaved). When a child fails, the
// others are stopped (SIGTERM), its output and an error naming the seed
// are printed, and its exit code returned (1 when killed by a signal);
// SIGINT/SIGTERM of this process stop every child and return 130.
int runSeedCommands(const std::vector<SeedCommand>& commands, int jobs);

}  // namespace imanav::cli
