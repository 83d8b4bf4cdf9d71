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
#include "test_files.hpp"

namespace imanav::test {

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
