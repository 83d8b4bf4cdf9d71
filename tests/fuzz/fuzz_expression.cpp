// Fuzz target: the `${...}` expression parser of graph files
// (evaluateExpression; docs/architecture.md). Bad expressions must end in
// std::invalid_argument (the documented error, located by the graph loader).
#include <map>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "imanav/runtime/graph_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string expression(reinterpret_cast<const char*>(data), size);
  static const std::map<std::string, double> vars{{"imus", 5.0}, {"i", 2.0}, {"rate", 100.0}};
  try {
    imanav::evaluateExpression(expression, vars);
  } catch (const std::invalid_argument&) {
  } catch (const std::bad_alloc&) {
    imanav::fuzz::finding("std::bad_alloc", "evaluating an expression");
  } catch (const std::exception& e) {
    imanav::fuzz::finding("unexpected exception", e.what());
  }
  return 0;
}
