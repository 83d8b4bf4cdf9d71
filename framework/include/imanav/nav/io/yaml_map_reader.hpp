#pragma once
// Strict reading of a YAML map for configurations: typed values, defaults,
// unknown keys rejected, and every problem reported as a ConfigError naming
// SOURCE:LINE:COLUMN of the offending node (YAML::Node::Mark()).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "imanav/nav/io/data_error.hpp"

namespace imanav::nav::io {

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

}  // namespace imanav::nav::io
