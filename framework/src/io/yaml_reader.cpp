#include "imanav/io/yaml_reader.hpp"

#include <utility>

#include "imanav/base/units.hpp"
#include "imanav/io/fields.hpp"

namespace imanav::io {
namespace {

int oneBased(int zero_based) { return zero_based < 0 ? 0 : zero_based + 1; }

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
    throw ConfigError(SourceLocation::in(file.string(), oneBased(e.mark.line), oneBased(e.mark.column)), "YAML syntax error: " + e.msg);
  } catch (const YAML::BadFile&) {
    throw DataError(file.string(), 0, 0, "cannot open file", "check the file permissions");
  }
}

ConfigError configErrorAt(const std::string& source, const YAML::Node& node, std::string message, std::string hint) {
  const YAML::Mark mark = node.IsDefined() ? node.Mark() : YAML::Mark::null_mark();
  return ConfigError(SourceLocation::in(source, oneBased(mark.line), oneBased(mark.column)), std::move(message), std::move(hint));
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

YAML::Node YamlContext::loadFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(SourceLocation::in(path), "cannot open file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(SourceLocation::in(path, oneBased(e.mark.line), oneBased(e.mark.column)), "YAML syntax error: " + e.msg);
  }
}

void YamlContext::fail(const YAML::Node& node, std::string_view what) const {
  throw configErrorAt(file_, node, std::string(what));
}

YAML::Node YamlContext::require(const YAML::Node& map, const char* key) const {
  if (!map.IsMap()) fail(map, std::string("expected a map containing '") + key + "'");
  const YAML::Node n = map[key];
  if (!n) fail(map, std::string("missing key '") + key + "'");
  return n;
}

double YamlContext::quantity(const YAML::Node& node, std::string_view si_unit) const {
  if (!node.IsScalar()) fail(node, "expected a quantity such as '10 deg/h', in " + std::string(si_unit));
  try {
    return units::parseQuantity(node.Scalar(), si_unit);
  } catch (const units::UnitError& e) {
    fail(node, e.what());
  }
}

double YamlContext::quantity(const YAML::Node& map, const char* key, std::string_view si_unit) const {
  return quantity(require(map, key), si_unit);
}

double YamlContext::quantityOr(const YAML::Node& map, const char* key, std::string_view si_unit,
                               double fallback) const {
  if (!map.IsMap() || !map[key]) return fallback;
  return quantity(map[key], si_unit);
}

Eigen::Vector3d YamlContext::vector3(const YAML::Node& node, std::string_view si_unit) const {
  Eigen::Vector3d v;
  if (node.IsMap()) {
    const YAML::Node value = require(node, "value");
    const YAML::Node unit = require(node, "unit");
    if (!unit.IsScalar()) fail(unit, "expected a unit string");
    auto element = [&](const YAML::Node& e) {
      if (!e.IsScalar()) fail(e, "expected a number");
      try {
        return units::parseQuantity(e.Scalar() + " " + unit.Scalar(), si_unit);
      } catch (const units::UnitError& err) {
        fail(e, err.what());
      }
    };
    if (value.IsScalar()) return Eigen::Vector3d::Constant(element(value));
    if (!value.IsSequence() || value.size() != 3) fail(value, "expected a sequence of 3 numbers");
    for (int i = 0; i < 3; ++i) v(i) = element(value[i]);
    return v;
  }
  if (!node.IsSequence() || node.size() != 3) {
    fail(node, "expected a 3-vector: [x, y, z] or {value: [x, y, z], unit: ...}, in " + std::string(si_unit));
  }
  for (int i = 0; i < 3; ++i) v(i) = quantity(node[i], si_unit);
  return v;
}

Eigen::Vector3d YamlContext::vector3Or(const YAML::Node& map, const char* key, std::string_view si_unit,
                                       const Eigen::Vector3d& fallback) const {
  if (!map.IsMap() || !map[key]) return fallback;
  return vector3(map[key], si_unit);
}

std::string YamlContext::string(const YAML::Node& map, const char* key) const {
  const YAML::Node n = require(map, key);
  if (!n.IsScalar()) fail(n, std::string("expected a string for '") + key + "'");
  return n.Scalar();
}

}  // namespace imanav::io
