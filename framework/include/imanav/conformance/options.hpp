#pragma once
// What the conformance kit runs: parameters for plugins that need them,
// seeds, run lengths.
#include <cstdint>
#include <optional>
#include <string>

#include "imanav/base/config_node.hpp"

namespace imanav::conformance {

struct ConformanceOptions {
  // YAML map: plugin name -> that plugin's params map. Null: none given.
  ConfigNodePtr params;
  // Relative paths in `params` resolve against this directory.
  std::string params_dir;
  // Seeds of the filter checks: unset keeps the filter library's fixed
  // seeds; N uses N, N+1, N+2, N+3 for the linear, stability, Monte-Carlo and
  // determinism checks.
  std::optional<std::uint64_t> seed;
  // Shorter runs: 1e4 stability steps, 20 Monte-Carlo runs of up to 50 steps,
  // 500 source epochs, 5 s of node input.
  bool quick = false;
  // A plugin that needs parameters nobody gave fails instead of being skipped.
  bool strict = false;
  // Also load the default plugin search path next to the library under test,
  // so that nodes can build the filters they name.
  bool load_default_plugins = true;
  // Caps of a source run and length of the synthetic node input.
  int max_epochs = 2000;
  double max_seconds = 30.0;
};

// Reads a params file (a YAML map keyed by plugin name) into `o`; throws
// ConfigError if it cannot be read or is not a map of maps.
void loadParamsFile(const std::string& path, ConformanceOptions& o);

}  // namespace imanav::conformance
