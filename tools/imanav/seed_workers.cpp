#include "seed_workers.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "child_process.hpp"
#include "commands.hpp"

namespace imanav::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;
void onSignal(int s) { g_signal = s; }

struct Worker {
  std::size_t index = 0;  // into the commands
  pid_t pid = -1;
  int fd = -1;  // read end of the child's stdout and stderr
};

struct Outcome {
  bool done = false;
  int status = 0;
  std::string output;
};

Worker start(const std::string& exe, const SeedCommand& c, std::size_t index) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot create a pipe: ") + std::strerror(errno));
  std::vector<std::string> args = {exe};
  args.insert(args.end(), c.args.begin(), c.args.end());
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("cannot start seed ") + std::to_string(c.seed) + ": fork failed: " +
                             std::strerror(errno));
  }
  if (pid == 0) {
    setpgid(0, 0);  // a terminal's Ctrl-C reaches the parent only, which forwards it
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    execv(exe.c_str(), argv.data());
    std::fprintf(stderr, "imanav: error: cannot execute %s: %s\n", exe.c_str(), std::strerror(errno));
    _exit(127);
  }
  close(fds[1]);
  return {index, pid, fds[0]};
}

void printBlock(int seed, const std::string& output) {
  const std::string prefix = "[seed " + std::to_string(seed) + "] ";
  std::string block;
  std::size_t from = 0;
  while (from < output.size()) {
    std::size_t to = output.find('\n', from);
    if (to == std::string::npos) to = output.size();
    block += prefix + output.substr(from, to - from) + "\n";
    from = to + 1;
  }
  std::cerr << block << std::flush;
}

// The child's own error message: its last line that says "error", else its last line.
std::string errorLine(const std::string& output) {
  std::string last, error;
  std::size_t from = 0;
  while (from < output.size()) {
    std::size_t to = output.find('\n', from);
    if (to == std::string::npos) to = output.size();
    const std::string line = output.substr(from, to - from);
    if (!line.empty()) last = line;
    if (line.find("error") != std::string::npos) error = line;
    from = to + 1;
  }
  return error.empty() ? last : error;
}

}  // namespace

int runSeedCommands(const std::vector<SeedCommand>& commands, int jobs) {
  const std::string exe = selfExe();
  g_signal = 0;
  const auto old_int = std::signal(SIGINT, onSignal);
  const auto old_term = std::signal(SIGTERM, onSignal);
  std::vector<Outcome> outcomes(commands.size());
  std::vector<Worker> running;
  std::size_t next = 0, printed = 0;
  std::ptrdiff_t failed = -1;
  bool stopping = false;
  const auto stopAll = [&](int signal) {
    for (const auto& w : running) kill(w.pid, signal);
    stopping = true;
  };
  std::vector<char> buffer(1 << 16);
  try {
    for (;;) {
      while (!stopping && running.size() < static_cast<std::size_t>(jobs) && next < commands.size()) {
        running.push_back(start(exe, commands[next], next));
        ++next;
      }
      if (running.empty()) break;
      std::vector<pollfd> fds;
      for (const auto& w : running) fds.push_back({w.fd, POLLIN, 0});
      if (poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) {
        throw std::runtime_error(std::string("waiting for the seeds' processes: ") + std::strerror(errno));
      }
      if (g_signal && !stopping) stopAll(SIGINT);
      for (std::size_t i = fds.size(); i-- > 0;) {
        if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        Worker w = running[i];
        const ssize_t got = read(w.fd, buffer.data(), buffer.size());
        if (got > 0) {
          outcomes[w.index].output.append(buffer.data(), static_cast<std::size_t>(got));
          continue;
        }
        if (got < 0 && errno == EINTR) continue;
        close(w.fd);  // end of its output: the child is exiting
        int status = 0;
        while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
        }
        outcomes[w.index].done = true;
        outcomes[w.index].status = status;
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == kExitOk;
        if (!ok && !stopping) {
          failed = static_cast<std::ptrdiff_t>(w.index);
          stopAll(SIGTERM);
        }
      }
      while (failed < 0 && printed < commands.size() && outcomes[printed].done) {
        printBlock(commands[printed].seed, outcomes[printed].output);
        ++printed;
      }
    }
  } catch (...) {
    // Leave no child behind: stop and reap every running seed, then report.
    for (const auto& w : running) {
      kill(w.pid, SIGTERM);
      close(w.fd);
      int status = 0;
      while (waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    throw;
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  if (failed >= 0) {
    const SeedCommand& c = commands[static_cast<std::size_t>(failed)];
    const Outcome& o = outcomes[static_cast<std::size_t>(failed)];
    printBlock(c.seed, o.output);
    std::cerr << "imanav: error: seed " << c.seed << " failed (" << describeStatus(o.status) << "): " << errorLine(o.output)
              << "\n  the other seeds were stopped; its folder: " << c.folder << "\n";
    return WIFEXITED(o.status) ? WEXITSTATUS(o.status) : kExitFailure;
  }
  if (stopping) {
    std::cerr << "imanav: interrupted (signal " << static_cast<int>(g_signal) << "): every seed's process stopped\n";
    return 130;
  }
  return kExitOk;
}

}  // namespace imanav::cli
