#include "imanav/nav/yaml_quantity.hpp"

#include "imanav/units.hpp"

namespace imanav::nav {

YAML::Node YamlContext::loadFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open file");
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  }
}

std::string YamlContext::where(const YAML::Node& node) const {
  const YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) return file_;
  return file_ + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void YamlContext::fail(const YAML::Node& node, std::string_view what) const {
  throw ConfigError(where(node) + ": " + std::string(what));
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

}  // namespace imanav::nav
