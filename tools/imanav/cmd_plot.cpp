#include <iostream>

#include "commands.hpp"
#include "run_plots.hpp"

namespace imanav::cli {

namespace {

struct PlotArgs {
  std::string run_dir;
  std::string out;
};

void addPlotCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("plot", "Draw the plots of a run directory (PNGs, with Python 3 and matplotlib)");
  auto a = std::make_shared<PlotArgs>();
  cmd->add_option("run_dir", a->run_dir, "Directory written by `imanav run --out`")->required();
  cmd->add_option("--out", a->out, "Directory for the PNGs (default RUN_DIR/plots)");
  cmd->callback([&action, a] {
    action = [a] {
      const PlotOutcome outcome = writePlots(a->run_dir, a->out);
      if (outcome.ok) return kExitOk;
      std::cerr << "imanav plot: error: " << outcome.problem << "\n";
      return kExitFailure;
    };
  });
}

}  // namespace

const CommandRegistration kRegistration{"plot", addPlotCommand};

}  // namespace imanav::cli
