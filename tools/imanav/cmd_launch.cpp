// `imanav launch GRAPH [--out DIR]`: runs every process of a split graph on
// this machine (`imanav run GRAPH --process P` each), over DDS on loopback
// (configs/dds/loopback.xml), supervises them, gathers their logs in
// DIR/logs/P.log and stops them cleanly, also on Ctrl-C. A process other
// than "main" that dies is reported (its consumers go on degraded) and, with
// --restart, started again so that it rejoins, while main runs. Once main
// has ended, a process still running after a grace period (one restarted
// too late to see the ends of its inputs) is stopped; a process that does
// not stop on SIGINT (stopped, hung) is killed after another.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <thread>

#include "child_process.hpp"
#include "commands.hpp"
#include "imanav/runtime/deployment.hpp"
#include "imanav/runtime/graph_spec.hpp"
#include "imanav/runtime/run_summary.hpp"

namespace imanav::cli {

namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_signal = 0;
void onSignal(int s) { g_signal = s; }

struct LaunchArgs {
  std::string file;
  std::string out;
  std::vector<std::string> sets;
  std::string log_level;
  int restarts = 0;
  int domain = -1;
};

struct Child {
  std::string process;
  pid_t pid = -1;
  int restarts_left = 0;
  int status = 0;
  bool done = false;
};

pid_t spawn(const LaunchArgs& a, const std::string& exe, const std::string& process, const fs::path& out,
            int domain) {
  // The parts print no Table 2: launch prints it once, when main has written summary.json.
  std::vector<std::string> args = {exe, "run", a.file, "--process", process, "--out", out.string(), "--no-table"};
  for (const auto& s : a.sets) args.insert(args.end(), {"--set", s});
  if (!a.log_level.empty()) args.insert(args.end(), {"--log-level", a.log_level});
  const fs::path log = out / "logs" / (process + ".log");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid > 0) return pid;
  setpgid(0, 0);  // Ctrl-C reaches the launcher, which forwards it
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd >= 0) {
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    close(fd);
  }
  setenv("IMANAV_DDS_DOMAIN", std::to_string(domain).c_str(), 1);
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  execv(exe.c_str(), argv.data());
  std::fprintf(stderr, "exec %s failed: %s\n", exe.c_str(), std::strerror(errno));
  _exit(127);
}

void writePids(const fs::path& out, const std::vector<Child>& children, int domain) {
  std::ofstream f(out / "launch.json");
  f << "{\"domain\": " << domain << ", \"processes\": {";
  for (std::size_t k = 0; k < children.size(); ++k)
    f << (k ? ", " : "") << "\"" << children[k].process << "\": " << (children[k].done ? -1 : children[k].pid);
  f << "}}\n";
}

int runLaunch(const LaunchArgs& a) {
  const GraphSpec spec = loadGraphSpec(a.file, a.sets);
  std::set<std::string> names;
  for (const auto& n : spec.nodes) names.insert(processOf(n));
  std::vector<std::string> order;
  for (const auto& n : names)
    if (n != "main") order.push_back(n);
  if (names.count("main")) order.insert(order.begin(), "main");

  const fs::path out = a.out.empty() ? fs::temp_directory_path() / ("imanav-launch-" + std::to_string(getpid()))
                                     : fs::absolute(a.out);
  fs::create_directories(out / "logs");
  // A domain of its own per launch, so that parallel launches never meet.
  int domain = a.domain;
  if (domain < 0) {
    const char* env = std::getenv("IMANAV_DDS_DOMAIN");
    domain = env ? std::atoi(env) : 1 + static_cast<int>(getpid() % 200);
  }
  const std::string exe = selfExe();
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  std::vector<Child> children;
  for (const auto& p : order) children.push_back({p, spawn(a, exe, p, out, domain), a.restarts});
  writePids(out, children, domain);
  std::printf("imanav launch: graph '%s', %zu processes on DDS domain %d, logs in %s\n", spec.name.c_str(),
              children.size(), domain, (out / "logs").c_str());
  for (const auto& c : children) std::printf("  %-16s pid %d\n", c.process.c_str(), static_cast<int>(c.pid));
  std::fflush(stdout);

  using Clock = std::chrono::steady_clock;
  constexpr auto kGrace = std::chrono::seconds(5);
  bool forwarded = false;
  bool main_failed = false;
  bool main_done = false;
  bool killed = false;
  Clock::time_point main_end{}, stop_sent{};
  auto stopOthers = [&](int sig) {
    for (const auto& c : children)
      if (!c.done) kill(c.pid, sig);
  };
  auto running = [&] {
    for (const auto& c : children)
      if (!c.done) return true;
    return false;
  };
  while (running()) {
    if (g_signal && !forwarded) {
      std::printf("imanav launch: signal %d, stopping every process (they finish their work)\n", static_cast<int>(g_signal));
      stopOthers(SIGINT);
      forwarded = true;
      stop_sent = Clock::now();
    }
    if (main_done && !forwarded && Clock::now() - main_end > kGrace) {
      for (const auto& c : children)
        if (!c.done)
          std::printf("imanav launch: main has ended; stopping %s (pid %d), whose inputs have ended\n",
                      c.process.c_str(), static_cast<int>(c.pid));
      std::fflush(stdout);
      stopOthers(SIGINT);
      forwarded = true;
      stop_sent = Clock::now();
    }
    if (forwarded && !killed && Clock::now() - stop_sent > kGrace) {
      for (const auto& c : children)
        if (!c.done)
          std::printf("imanav launch: %s (pid %d) did not stop on SIGINT; killing it\n", c.process.c_str(),
                      static_cast<int>(c.pid));
      std::fflush(stdout);
      stopOthers(SIGKILL);
      killed = true;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    for (auto& c : children) {
      if (c.pid != pid || c.done) continue;
      c.status = status;
      const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
      std::printf("imanav launch: %s (pid %d): %s\n", c.process.c_str(), static_cast<int>(pid), describeStatus(status).c_str());
      if (!clean && c.process != "main" && c.restarts_left > 0 && !forwarded && !main_done) {
        --c.restarts_left;
        c.pid = spawn(a, exe, c.process, out, domain);
        std::printf("imanav launch: %s restarted (pid %d) to rejoin\n", c.process.c_str(), static_cast<int>(c.pid));
      } else {
        c.done = true;
        if (c.process == "main") {
          main_done = true;
          main_end = Clock::now();
          if (!clean) main_failed = true;
        }
      }
      writePids(out, children, domain);
      std::fflush(stdout);
    }
    if (main_failed && !forwarded) {
      stopOthers(SIGTERM);
      forwarded = true;
      stop_sent = Clock::now();
    }
  }
  const auto summary = out / "summary.json";
  if (fs::exists(summary)) std::cout << formatTable2(readRunSummary(summary.string()));
  for (const auto& c : children) {
    if (c.process == "main") {
      if (WIFEXITED(c.status)) return WEXITSTATUS(c.status);
      return kExitFailure;
    }
  }
  return kExitOk;
}

void addLaunchCommand(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("launch", "Start every process of a split graph on this machine (DDS on loopback)");
  auto a = std::make_shared<LaunchArgs>();
  cmd->add_option("graph", a->file, "Pipeline YAML file with `process:` keys")->required();
  cmd->add_option("--out", a->out, "Directory for outputs and logs/<process>.log");
  cmd->add_option("--set", a->sets, "Override a value in every process: dotted.path=value (repeatable)");
  cmd->add_option("--log-level", a->log_level, "Log level of every process");
  cmd->add_option("--restart", a->restarts, "Restart a failed process other than main this many times")->check(CLI::Range(0, 100));
  cmd->add_option("--domain", a->domain, "DDS domain id (default: $IMANAV_DDS_DOMAIN, else from the launcher's pid)")
      ->check(CLI::Range(0, 230));
  cmd->callback([&action, a] { action = [a] { return runLaunch(*a); }; });
}

const CommandRegistration kRegistration{"launch", addLaunchCommand};

}  // namespace

}  // namespace imanav::cli
