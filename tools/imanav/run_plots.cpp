#include "run_plots.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include <boost/dll/runtime_symbol_info.hpp>

extern char** environ;

namespace imanav::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kInstallHint =
    "on Debian: apt-get install python3 python3-matplotlib python3-numpy (tools/setup.sh installs them), "
    "or point IMANAV_PYTHON at a Python 3 with matplotlib";

// Exit status of `args` (the program searched on PATH), or -1 when it could
// not be started or was killed.
// `quiet` sends its stdout and stderr to /dev/null.
int runProcess(const std::vector<std::string>& args, bool quiet) {
  std::cout.flush();  // what imanav printed comes before the child's output
  std::cerr.flush();
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string findScript() {
  std::vector<fs::path> candidates;
  boost::dll::fs::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (!ec) candidates.push_back(fs::path(exe.string()).parent_path().parent_path() / "share/imanav/tools/plot_run.py");
  candidates.push_back(fs::path(IMANAV_SOURCE_TOOLS_DIR) / "plot_run.py");
  for (const auto& c : candidates) {
    std::error_code exists_ec;
    if (fs::exists(c, exists_ec)) return c.string();
  }
  return {};
}

// The first interpreter that imports matplotlib, or "" with what was tried in `tried`.
std::string findPython(std::string& tried) {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("IMANAV_PYTHON"); env && *env) {
    candidates.emplace_back(env);
  } else {
    candidates = {"/usr/bin/python3", "python3"};
  }
  for (const auto& python : candidates) {
    const int rc = runProcess({python, "-c", "import matplotlib"}, true);
    if (rc == 0) return python;
    tried += (tried.empty() ? "" : "; ") + python + (rc < 0 ? ": not found" : ": cannot import matplotlib");
  }
  return {};
}

}  // namespace

PlotOutcome writePlots(const std::string& run_dir, const std::string& plot_dir) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) {
    return {false, run_dir + " is not a directory (a folder written by `imanav run --out`)"};
  }
  const std::string script = findScript();
  if (script.empty()) {
    return {false, "plot_run.py not found (looked in share/imanav/tools next to imanav and in " +
                       std::string(IMANAV_SOURCE_TOOLS_DIR) + ")"};
  }
  std::string tried;
  const std::string python = findPython(tried);
  if (python.empty()) return {false, "no Python 3 with matplotlib (" + tried + "); " + kInstallHint};
  std::vector<std::string> args{python, script, run_dir};
  if (!plot_dir.empty()) {
    args.emplace_back("--out");
    args.push_back(plot_dir);
  }
  const int rc = runProcess(args, false);
  if (rc != 0) return {false, script + " failed on " + run_dir + " (exit status " + std::to_string(rc) + ", see above)"};
  return {true, {}};
}

}  // namespace imanav::cli
