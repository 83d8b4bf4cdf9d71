#include "scratch_dir.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace imanav::conformance::detail {

namespace fs = std::filesystem;

ScratchDir::ScratchDir() {
  std::error_code ec;
  std::string pattern = (fs::temp_directory_path(ec) / "imanav-conformance-XXXXXX").string();
  if (!ec && ::mkdtemp(pattern.data())) path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  if (!path_.empty()) fs::remove_all(path_, ec);
}

std::map<std::string, std::string> ScratchDir::takeFiles() {
  std::map<std::string, std::string> out;
  if (path_.empty()) return out;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(path_, ec)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    out[fs::relative(e.path(), path_).string()] = bytes.str();
  }
  for (const auto& e : fs::directory_iterator(path_, ec)) fs::remove_all(e.path(), ec);
  return out;
}

}  // namespace imanav::conformance::detail
