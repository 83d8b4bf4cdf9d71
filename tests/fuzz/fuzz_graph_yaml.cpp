// Fuzz target: loading and validating a pipeline YAML file (loadGraphSpec:
// includes, vars, templates, expressions, connections). Errors must be
// ConfigErrors with file:line:column.
#include "fuzz_support.hpp"
#include "imanav/runtime/graph_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = imanav::fuzz::writeScratch("graph.yaml", {reinterpret_cast<const char*>(data), size});
  imanav::fuzz::expectLocatedErrors([&] { imanav::loadGraphSpec(file.string()); });
  return 0;
}
