#include "imanav/nav/io/validation_yaml.hpp"

#include "imanav/nav/io/yaml_map_reader.hpp"

namespace imanav::nav::io {
namespace {

Policy policyFrom(const YamlMapReader& map, const std::string& key, Policy fallback) {
  if (!map.has(key)) return fallback;
  const std::string name = map.text(key);
  if (name == "error") return Policy::Error;
  if (name == "warn") return Policy::Warn;
  map.fail(map.required(key), key + ": unknown policy '" + name + "'", "use error or warn");
}

}  // namespace

ValidationOptions validationFromYaml(const YAML::Node& node, const std::string& source, ValidationOptions defaults) {
  const YamlMapReader map(node, source, "validation");
  map.rejectUnknownKeys({"max_gap_factor", "nominal_interval_s", "on_bad_record", "on_gap"});
  ValidationOptions options = defaults;
  options.max_gap_factor = map.number("max_gap_factor", defaults.max_gap_factor);
  options.nominal_interval_s = map.number("nominal_interval_s", defaults.nominal_interval_s);
  if (options.nominal_interval_s < 0.0) map.fail(map.required("nominal_interval_s"), "nominal_interval_s must not be negative");
  options.on_bad_record = policyFrom(map, "on_bad_record", defaults.on_bad_record);
  options.on_gap = policyFrom(map, "on_gap", defaults.on_gap);
  return options;
}

}  // namespace imanav::nav::io
