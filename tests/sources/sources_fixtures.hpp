#pragma once
// Helpers for the source/sink plugin tests: temp dirs, graphs written on the
// fly and run in-process with the built-in plugins, the imanav binary, CSV
// files read back.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "imanav/runtime/executor.hpp"
#include "imanav/runtime/graph.hpp"
#include "imanav_cli.hpp"
#include "test_files.hpp"

namespace imanav::test {

namespace fs = std::filesystem;

inline std::size_t lineCount(const fs::path& path) {
  const std::string text = readFile(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

inline PluginRegistry& builtinPlugins() {
  static PluginRegistry registry;
  static bool loaded = false;
  if (!loaded) {
    std::vector<std::string> errors;
    registry.loadDirectory(IMANAV_BUILTIN_PLUGIN_DIR, errors);
    loaded = true;
  }
  return registry;
}

// Writes `yaml` to <dir>/graph.yaml, builds and runs it with outputs in `out`.
inline RunStats runGraph(const fs::path& dir, const std::string& yaml, const fs::path& out,
                         const std::vector<std::string>& sets = {}) {
  const std::string file = writeFile(dir / "graph.yaml", yaml);
  const GraphSpec spec = loadGraphSpec(file, sets);
  auto graph = Graph::build(spec, builtinPlugins(), BuildOptions{out.string(), "warn"});
  return makeExecutor(spec.executor)->run(*graph);
}

// The numeric fields of a CSV file (header skipped), one vector per row.
inline std::vector<std::vector<double>> readCsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, ',')) row.push_back(std::stod(field));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace imanav::test
