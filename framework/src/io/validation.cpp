#include "imanav/io/validation.hpp"

#include <utility>

namespace imanav::io {
namespace {

Policy policyFrom(const ConfigMap& map, const std::string& key, Policy fallback) {
  if (!map.has(key)) return fallback;
  const std::string name = map.text(key);
  if (name == "error") return Policy::Error;
  if (name == "warn") return Policy::Warn;
  map.failAtKey(key, key + ": unknown policy '" + name + "'", "use error or warn");
}

}  // namespace

ValidationOptions validationFrom(const ConfigMap& map, ValidationOptions defaults) {
  map.rejectUnknownKeys({"max_gap_factor", "nominal_interval_s", "on_bad_record", "on_gap"});
  ValidationOptions options = defaults;
  options.max_gap_factor = map.number("max_gap_factor", defaults.max_gap_factor);
  options.nominal_interval_s = map.number("nominal_interval_s", defaults.nominal_interval_s);
  if (options.nominal_interval_s < 0.0) map.failAtKey("nominal_interval_s", "nominal_interval_s must not be negative");
  options.on_bad_record = policyFrom(map, "on_bad_record", defaults.on_bad_record);
  options.on_gap = policyFrom(map, "on_gap", defaults.on_gap);
  return options;
}

void ReadReport::warn(std::string message) {
  ++warning_count;
  if (warnings.size() < kMaxStoredWarnings) warnings.push_back(std::move(message));
}

void ReadReport::countSkipped(std::string message) {
  ++skipped;
  warn(std::move(message));
}

void ReadReport::countGap(std::string message) {
  ++gaps;
  warn(std::move(message));
}

void ReadReport::countRecords(Timestamp t, std::size_t count) {
  if (records == 0) first_t = t;
  last_t = t;
  records += count;
}

}  // namespace imanav::io
