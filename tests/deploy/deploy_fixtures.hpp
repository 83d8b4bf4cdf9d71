#pragma once
// Helpers for the split-graph tests: run the imanav binary (launch or run),
// bounded in time, and read what it wrote.
#include <sys/wait.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>

#include "test_files.hpp"

namespace imanav::test {

namespace fs = std::filesystem;

inline std::string imanavBinary() { return std::string(IMANAV_BINARY_DIR) + "/bin/imanav"; }

// A DDS domain of this test process's own (parallel ctest runs never meet).
inline int testDomain() { return 1 + static_cast<int>(::getpid() % 200); }

// Runs `imanav ARGS` with a time limit; returns the exit code (124: timeout).
inline int runImanav(const std::string& args, const fs::path& log, int seconds = 120) {
  const std::string cmd = "IMANAV_DDS_DOMAIN=" + std::to_string(testDomain()) + " timeout -k 5 " +
                          std::to_string(seconds) + " " + imanavBinary() + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Waits up to 30 s until `csv` holds `rows` rows (of about 280 bytes, as
// the three-layer solution's) and says whether it does: a fused solution
// that flows, rather than a fixed time, since DDS discovery on a loaded
// machine can take seconds.
inline bool waitForRows(const fs::path& csv, std::uintmax_t rows) {
  auto bytes = [&] {
    std::error_code ec;
    const auto size = fs::file_size(csv, ec);
    return ec ? std::uintmax_t{0} : size;
  };
  for (int k = 0; k < 600 && bytes() < rows * 280; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return bytes() >= rows * 280;
}

// Everything under dir/logs, for failure messages.
inline std::string allLogs(const fs::path& dir) {
  std::string text;
  if (!fs::exists(dir / "logs")) return text;
  for (const auto& e : fs::directory_iterator(dir / "logs")) text += "== " + e.path().filename().string() + "\n" + readFile(e.path());
  return text;
}

}  // namespace imanav::test
