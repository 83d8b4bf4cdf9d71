#include "imanav/nav/io/yaml_map_reader.hpp"

#include <utility>

#include "imanav/nav/io/fields.hpp"

namespace imanav::nav::io {
namespace {

std::size_t oneBased(int zero_based) { return zero_based < 0 ? 0 : static_cast<std::size_t>(zero_based) + 1; }

std::string knownKeyList(std::initializer_list<std::string_view> known) {
  std::string list;
  for (const auto key : known) list.append(list.empty() ? "" : ", ").append(key);
  return list;
}

void requireScalar(const YAML::Node& node, const std::string& source, const char* expected) {
  if (!node.IsScalar()) throw configErrorAt(source, node, std::string("expected ") + expected);
}

}  // namespace

YAML::Node loadYamlFile(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw DataError(file.string(), 0, 0, "file not found");
  try {
    return YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file.string(), oneBased(e.mark.line), oneBased(e.mark.column), "YAML syntax error: " + e.msg);
  } catch (const YAML::BadFile&) {
    throw DataError(file.string(), 0, 0, "cannot open file", "check the file permissions");
  }
}

ConfigError configErrorAt(const std::string& source, const YAML::Node& node, std::string message, std::string hint) {
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  return ConfigError(source, oneBased(mark.line), oneBased(mark.column), std::move(message), std::move(hint));
}

double yamlFiniteNumber(const YAML::Node& node, const std::string& source) {
  requireScalar(node, source, "a number");
  const Parsed<double> parsed = parseFiniteDouble(node.Scalar());
  if (!parsed.value) throw configErrorAt(source, node, parsed.problem);
  return *parsed.value;
}

std::int64_t yamlInteger(const YAML::Node& node, const std::string& source) {
  requireScalar(node, source, "an integer");
  const Parsed<std::int64_t> parsed = parseInteger(node.Scalar());
  if (!parsed.value) throw configErrorAt(source, node, parsed.problem);
  return *parsed.value;
}

std::string yamlText(const YAML::Node& node, const std::string& source) {
  requireScalar(node, source, "a text value");
  return node.Scalar();
}

bool yamlFlag(const YAML::Node& node, const std::string& source) {
  requireScalar(node, source, "true or false");
  bool value = false;
  if (!YAML::convert<bool>::decode(node, value)) {
    throw configErrorAt(source, node, "'" + node.Scalar() + "' is not a boolean", "write true or false");
  }
  return value;
}

std::vector<double> yamlNumberList(const YAML::Node& node, const std::string& source, std::size_t count) {
  if (!node.IsSequence() || node.size() != count) {
    throw configErrorAt(source, node, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  for (const auto& element : node) values.push_back(yamlFiniteNumber(element, source));
  return values;
}

YamlMapReader::YamlMapReader(const YAML::Node& node, std::string source, std::string what)
    : node_(node), source_(std::move(source)), what_(std::move(what)) {
  if (!node_.IsMap()) throw configErrorAt(source_, node_, what_ + " must be a YAML map (key: value lines)");
}

bool YamlMapReader::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMapReader::required(const std::string& key) const {
  YAML::Node value = node_[key];
  if (!value) throw configErrorAt(source_, node_, what_ + ": missing required key '" + key + "'");
  return value;
}

YAML::Node YamlMapReader::optional(const std::string& key) const { return node_[key]; }

double YamlMapReader::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlMapReader::number(const std::string& key) const { return yamlFiniteNumber(required(key), source_); }

std::int64_t YamlMapReader::integer(const std::string& key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}

std::int64_t YamlMapReader::integer(const std::string& key) const { return yamlInteger(required(key), source_); }

std::string YamlMapReader::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::string YamlMapReader::text(const std::string& key) const { return yamlText(required(key), source_); }

bool YamlMapReader::flag(const std::string& key, bool fallback) const {
  return has(key) ? yamlFlag(required(key), source_) : fallback;
}

void YamlMapReader::rejectUnknownKeys(std::initializer_list<std::string_view> known) const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    bool is_known = false;
    for (const auto candidate : known) is_known = is_known || candidate == key;
    if (!is_known) {
      throw configErrorAt(source_, entry.first, what_ + ": unknown key '" + key + "'",
                          "known keys: " + knownKeyList(known));
    }
  }
}

void YamlMapReader::fail(const YAML::Node& at, std::string message, std::string hint) const {
  throw configErrorAt(source_, at.IsDefined() ? at : node_, std::move(message), std::move(hint));
}

}  // namespace imanav::nav::io
