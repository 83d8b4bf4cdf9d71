#pragma once
// The imanav binary of this build, run from a test: exit code and output.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "test_files.hpp"

namespace imanav::test {

// Runs `imanav ARGS` (a shell command line); returns the exit code (-1 when
// killed), its stdout and stderr in `output`.
inline int runImanav(const std::string& args, std::string* output = nullptr) {
  const std::filesystem::path log = freshDir("cli") / "output.txt";
  const std::string cmd = std::string(IMANAV_BINARY_DIR) + "/bin/imanav " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  if (output) *output = readFile(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace imanav::test
