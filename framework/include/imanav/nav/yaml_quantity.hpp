#pragma once
// Reading physical quantities from YAML through imanav::units. Every error
// names the file and the line:column of the offending node (1-based), e.g.
//   configs/x.yaml:12:9: gyro.bias: invalid unit 'furlong' ...
// Accepted forms for a scalar: a number (already SI) or "<number> <unit>".
// For a 3-vector: a sequence of three scalars ([1 deg, 2 deg, 0]) or a map
// {value: [1, 2, 0], unit: deg} (the unit applies to every element; the map
// form also accepts a scalar value).
#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <string_view>
#include <yaml-cpp/yaml.h>

namespace imanav::nav {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Context used to format error locations.
class YamlContext {
 public:
  explicit YamlContext(std::string file) : file_(std::move(file)) {}

  // Loads a YAML file; parse errors are reported as file:line:column.
  static YAML::Node loadFile(const std::string& path);

  const std::string& file() const { return file_; }

  // "file:line:column" of a node (the file alone if the node has no mark).
  std::string where(const YAML::Node& node) const;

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

}  // namespace imanav::nav
