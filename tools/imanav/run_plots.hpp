#pragma once
// The plots of a run folder (`imanav plot`, `imanav run --plots`): drawn by
// tools/plot_run.py with a Python 3 that has matplotlib (Debian's
// python3-matplotlib, installed by tools/setup.sh).
#include <string>

namespace imanav::cli {

struct PlotOutcome {
  bool ok = false;
  std::string problem;  // why no plots were written, with a hint; empty when ok
};

// Runs plot_run.py on `run_dir` (PNGs into `plot_dir`, default RUN_DIR/plots);
// its own output ("plots: ... in DIR") goes to stdout/stderr. The script is
// share/imanav/tools/plot_run.py next to the installed imanav, else the
// source tree's tools/plot_run.py this build came from. The interpreter is
// $IMANAV_PYTHON if set, else the first of /usr/bin/python3 and python3 on
// PATH that imports matplotlib.
PlotOutcome writePlots(const std::string& run_dir, const std::string& plot_dir = {});

}  // namespace imanav::cli
