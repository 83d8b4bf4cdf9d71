#pragma once
// What the DDS tests share: a domain id and topic names of their own (so
// parallel ctest runs never see each other), the loopback configuration,
// waiting for events with a bound, and a helper process that is always
// killed and reaped.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "imanav/dds/dds.hpp"

extern char** environ;

namespace imanav::dds::test {

inline const std::string kLoopbackConfig = IMANAV_SOURCE_DIR "/configs/dds/loopback.xml";

// $IMANAV_DDS_DOMAIN, else one derived from this process id.
inline std::uint32_t testDomainId() {
  return Domain::idFromEnvironment(1 + static_cast<std::uint32_t>(::getpid()) % 200);
}

inline std::string testTopic(const std::string& what) {
  return "imanav/test_" + std::to_string(::getpid()) + "/" + what;
}

// The next event that is not of a kind in `skip`, waiting at most `timeout`.
inline std::optional<StreamEvent> nextEvent(StreamReader& reader, std::chrono::milliseconds timeout,
                                            std::vector<StreamEvent::Kind> skip = {}) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  StreamEvent e;
  for (;;) {
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero() || !reader.next(e, left)) return std::nullopt;
    bool skipped = false;
    for (auto k : skip) skipped = skipped || e.kind == k;
    if (!skipped) return e;
  }
}

// A child process, killed (SIGKILL) and reaped when this goes away.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], nullptr, nullptr, args.data(), environ) != 0) pid_ = -1;
  }
  ~ChildProcess() { kill(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }

  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  // Exit code once it exits within `timeout`, else nullopt (still running).
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return std::nullopt;
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace imanav::dds::test
