#pragma once
// Files of the tests, shared by every test area: a fresh temporary folder,
// a file written and read back whole.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace imanav::test {

// <tmp>/imanav-<name>-<random>, created.
inline std::filesystem::path freshDir(const std::string& name) {
  static std::mt19937_64 rng(std::random_device{}());
  auto dir = std::filesystem::temp_directory_path() / ("imanav-" + name + "-" + std::to_string(rng()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string writeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace imanav::test
