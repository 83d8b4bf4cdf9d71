#pragma once
// The strict YAML reader of imanav's configuration files: typed values,
// defaults, unknown keys rejected, physical quantities with units, and every
// problem reported as a ConfigError naming SOURCE:LINE:COLUMN of the offending
// node (YAML::Node::Mark()).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "imanav/base/config_error.hpp"
#include "imanav/io/data_error.hpp"
#include "imanav/io/validation.hpp"

namespace imanav::io {

// Parses a YAML file: DataError when it is missing, ConfigError (with line
// and column) for a syntax error.
YAML::Node loadYamlFile(const std::filesystem::path& file);

// A ConfigError located at node (at its parent's position when node has no mark).
ConfigError configErrorAt(const std::string& source, const YAML::Node& node, std::string message,
                          std::string hint = {});

// Scalar conversions of a single node; throw ConfigError.
double yamlFiniteNumber(const YAML::Node& node, const std::string& source);
std::int64_t yamlInteger(const YAML::Node& node, const std::string& source);
std::string yamlText(const YAML::Node& node, const std::string& source);
bool yamlFlag(const YAML::Node& node, const std::string& source);
// A sequence of exactly `count` finite numbers.
std::vector<double> yamlNumberList(const YAML::Node& node, const std::string& source, std::size_t count);

class YamlMapReader {
 public:
  // source: the YAML file name (or any name) used in error messages;
  // what: what the map describes, e.g. "IMU CSV options". Throws unless node is a map.
  YamlMapReader(const YAML::Node& node, std::string source, std::string what);

  bool has(const std::string& key) const;
  // The value of a required key; throws ConfigError when it is absent.
  YAML::Node required(const std::string& key) const;
  YAML::Node optional(const std::string& key) const;  // undefined node when absent

  double number(const std::string& key, double fallback) const;
  double number(const std::string& key) const;
  std::int64_t integer(const std::string& key, std::int64_t fallback) const;
  std::int64_t integer(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string text(const std::string& key) const;
  bool flag(const std::string& key, bool fallback) const;

  // Throws ConfigError at the first key not in known.
  void rejectUnknownKeys(std::initializer_list<std::string_view> known) const;

  [[noreturn]] void fail(const YAML::Node& at, std::string message, std::string hint = {}) const;
  const std::string& source() const { return source_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string source_;
  std::string what_;
};

// Physical quantities of one YAML file read through imanav::units.
// Accepted forms for a scalar: a number (already SI) or "<number> <unit>".
// For a 3-vector: a sequence of three scalars ([1 deg, 2 deg, 0]) or a map
// {value: [1, 2, 0], unit: deg} (the unit applies to every element; the map
// form also accepts a scalar value). Every error is a ConfigError at the
// offending node, e.g. "configs/x.yaml:12:9: error: invalid unit 'furlong' ...".
class YamlContext {
 public:
  explicit YamlContext(std::string file) : file_(std::move(file)) {}

  // Loads a YAML file; a missing file and a syntax error are both ConfigError.
  static YAML::Node loadFile(const std::string& path);

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const YAML::Node& node, std::string_view what) const;

  // map[key], failing with the map's location if the key is missing.
  YAML::Node require(const YAML::Node& map, const char* key) const;

  double quantity(const YAML::Node& node, std::string_view si_unit) const;
  double quantity(const YAML::Node& map, const char* key, std::string_view si_unit) const;
  double quantityOr(const YAML::Node& map, const char* key, std::string_view si_unit, double fallback) const;
  Eigen::Vector3d vector3(const YAML::Node& node, std::string_view si_unit) const;
  Eigen::Vector3d vector3Or(const YAML::Node& map, const char* key, std::string_view si_unit,
                            const Eigen::Vector3d& fallback) const;
  std::string string(const YAML::Node& map, const char* key) const;

 private:
  std::string file_;
};

// ValidationOptions from a YAML map:
//   { max_gap_factor: 10, nominal_interval_s: 0.005, on_bad_record: error|warn, on_gap: error|warn }
// Keys left out keep their value from defaults. Throws ConfigError.
ValidationOptions validationFromYaml(const YAML::Node& node, const std::string& source,
                                     ValidationOptions defaults);

}  // namespace imanav::io
