#pragma once
// Helpers for the runtime tests: temp dirs, a registry with the test
// plugins, graph files written on the fly.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"

namespace imanav::test {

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

inline void loadTestPlugins(PluginRegistry& r) {
  for (const char* name : {"test_ticker", "test_mixer", "test_recorder"}) {
    r.loadLibrary(std::string(IMANAV_TEST_PLUGIN_DIR) + "/libimanav_" + name + ".so");
  }
}

// Builds and runs a graph file, returning the run statistics.
inline RunStats runGraphFile(const std::string& file, const std::string& out_dir,
                             const std::vector<std::string>& sets = {}) {
  PluginRegistry registry;
  loadTestPlugins(registry);
  const GraphSpec spec = loadGraphSpec(file, sets);
  auto graph = Graph::build(spec, registry, BuildOptions{out_dir, "warn"});
  return makeExecutor(spec.executor)->run(*graph);
}

}  // namespace imanav::test
