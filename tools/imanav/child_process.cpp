#include "child_process.hpp"

#include <sys/wait.h>

#include <filesystem>
#include <stdexcept>

namespace imanav::cli {

std::string selfExe() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the imanav executable (/proc/self/exe): " + ec.message());
  return p.string();
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

}  // namespace imanav::cli
