#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "imanav/runtime/run_summary.hpp"

namespace imanav::cli {

namespace {

void addReportCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("report", "Print the paper's Table 2 layout for a run directory");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("run_dir", *dir, "Directory written by `imanav run --out`")->required();
  cmd->callback([&action, dir] {
    action = [dir] {
      const auto path = std::filesystem::path(*dir) / "summary.json";
      if (!std::filesystem::exists(path)) {
        std::cerr << "imanav report: " << path.string() << " does not exist (run a pipeline with a metrics node and --out)\n";
        return kExitFailure;
      }
      std::cout << formatTable2(readRunSummary(path.string()));
      return kExitOk;
    };
  });
}

const CommandRegistration kRegistration{"report", addReportCommand};

}  // namespace

}  // namespace imanav::cli
