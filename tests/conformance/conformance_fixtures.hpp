#pragma once
// Paths and helpers shared by the conformance kit tests.
#include <string>
#include <vector>

#include "imanav/conformance/conformance.hpp"

namespace imanav::conformance::test {

inline const std::string kTestPlugins = IMANAV_TEST_PLUGIN_DIR;
inline const std::string kBadPlugins = kTestPlugins + "/nonconforming";
inline const std::string kBuiltinPlugins = IMANAV_BUILTIN_PLUGIN_DIR;

inline std::string bad(const std::string& name) { return kBadPlugins + "/libimanav_" + name + ".so"; }
inline std::string good(const std::string& name) { return kTestPlugins + "/libimanav_" + name + ".so"; }

inline ConformanceOptions quick() {
  ConformanceOptions o;
  o.quick = true;
  return o;
}

// The names of the failing checks, in order.
inline std::vector<std::string> failed(const std::vector<CheckLine>& lines) {
  std::vector<std::string> out;
  for (const auto& l : lines) {
    if (!l.pass) out.push_back(l.check);
  }
  return out;
}

inline std::string report(const std::vector<CheckLine>& lines) {
  std::string out;
  for (const auto& l : lines) out += formatLine(l) + "\n";
  return out;
}

}  // namespace imanav::conformance::test
