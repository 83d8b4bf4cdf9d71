#pragma once
// The strict reader of imanav's YAML files (dataset meta.yaml, IMU CSV
// options, calibration, noise, motion and GNSS simulator files, calibration
// sessions): typed values with defaults, physical quantities with units,
// unknown and duplicated keys rejected, and every problem a ConfigError at
// SOURCE:LINE:COLUMN of the offending node. It reads the same located tree
// (ConfigNode) and the same scalar grammar (number_text.hpp) as the pipeline
// parameters (runtime/params.hpp), which collect all issues of a pipeline
// instead of stopping at the first.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "imanav/base/config_node.hpp"

namespace imanav {

// A ConfigError located at node.
[[noreturn]] void failAt(const ConfigNode& node, std::string message, std::string hint = {});

// Conversions of a single node; each throws a ConfigError at the node.
double configNumber(const ConfigNode& node);
std::int64_t configInteger(const ConfigNode& node);
std::string configText(const ConfigNode& node);
bool configFlag(const ConfigNode& node);
// A sequence of exactly `count` finite numbers.
std::vector<double> configNumberList(const ConfigNode& node, std::size_t count);
// A quantity: a number (already in si_unit) or "<number> <unit>", e.g. "10 deg/h".
double configQuantity(const ConfigNode& node, std::string_view si_unit);
// A 3-vector of quantities: [1 deg, 2 deg, 0], or {value: [1, 2, 0], unit: deg}
// (the unit applies to every element; the map form also accepts a scalar value).
Eigen::Vector3d configVector3(const ConfigNode& node, std::string_view si_unit);

// One YAML map read strictly. `what` names the map in messages, e.g.
// "dataset meta" or "imus entry". Constructing it throws unless node is a map
// without duplicated keys.
class ConfigMap {
 public:
  ConfigMap(ConfigNodePtr node, std::string what);

  bool has(const std::string& key) const;
  // The value of a required key; a ConfigError at the map when it is absent.
  const ConfigNodePtr& required(const std::string& key) const;
  ConfigNodePtr optional(const std::string& key) const;  // nullptr when absent
  ConfigMap map(const std::string& key) const;           // a required sub-map

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  std::int64_t integer(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  bool flag(const std::string& key, bool fallback) const;
  double quantity(const std::string& key, std::string_view si_unit) const;
  double quantity(const std::string& key, std::string_view si_unit, double fallback) const;
  Eigen::Vector3d vector3(const std::string& key, std::string_view si_unit) const;
  Eigen::Vector3d vector3(const std::string& key, std::string_view si_unit, const Eigen::Vector3d& fallback) const;
  // A sequence (possibly empty when allow_empty).
  const std::vector<ConfigNodePtr>& sequence(const std::string& key, bool allow_empty = false) const;

  // Throws a ConfigError at the first key not in known.
  void rejectUnknownKeys(std::initializer_list<std::string_view> known) const;

  // A ConfigError at `at`, or at the map when at is null.
  [[noreturn]] void fail(const ConfigNodePtr& at, std::string message, std::string hint = {}) const;
  // A ConfigError at the value of key (at the map when the key is absent).
  [[noreturn]] void failAtKey(const std::string& key, std::string message, std::string hint = {}) const;

  const ConfigNodePtr& node() const { return node_; }
  const std::string& what() const { return what_; }
  std::string source() const;  // the file name ("" when unknown)

 private:
  ConfigNodePtr node_;
  std::string what_;
};

}  // namespace imanav
