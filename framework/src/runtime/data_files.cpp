#include "imanav/runtime/data_files.hpp"

#include <cstdlib>
#include <filesystem>

#include <boost/dll/runtime_symbol_info.hpp>

namespace imanav {

namespace fs = std::filesystem;

std::vector<std::string> configSearchPath() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("IMANAV_CONFIG_DIR")) out.emplace_back(env);
  boost::dll::fs::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (!ec) out.push_back((fs::path(exe.string()).parent_path().parent_path() / "share" / "imanav" / "configs").string());
#ifdef IMANAV_SOURCE_CONFIG_DIR
  out.emplace_back(IMANAV_SOURCE_CONFIG_DIR);
#endif
  return out;
}

std::string configSearchPathText() {
  std::string out;
  for (const auto& d : configSearchPath()) out += (out.empty() ? "" : ", ") + d;
  return out;
}

std::string findConfigFile(const std::string& relative) {
  for (const auto& dir : configSearchPath()) {
    std::error_code ec;
    const fs::path p = fs::path(dir) / relative;
    if (fs::exists(p, ec)) return p.lexically_normal().string();
  }
  return {};
}

}  // namespace imanav
