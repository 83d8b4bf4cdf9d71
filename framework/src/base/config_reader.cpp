#include "imanav/base/config_reader.hpp"

#include <utility>

#include "imanav/base/number_text.hpp"
#include "imanav/base/units.hpp"

namespace imanav {
namespace {

std::string knownKeyList(std::initializer_list<std::string_view> known) {
  std::string list;
  for (const auto key : known) list.append(list.empty() ? "" : ", ").append(key);
  return list;
}

const ConfigNode& requireScalar(const ConfigNode& node, const char* expected) {
  if (!node.isScalar()) failAt(node, std::string("expected ") + expected + ", got a " + node.kindName());
  return node;
}

double quantityText(const ConfigNode& at, const std::string& text, std::string_view si_unit) {
  try {
    return units::parseQuantity(text, si_unit);
  } catch (const units::UnitError& e) {
    failAt(at, e.what());
  }
}

}  // namespace

void failAt(const ConfigNode& node, std::string message, std::string hint) {
  throw ConfigError(node.location(), std::move(message), std::move(hint));
}

double configNumber(const ConfigNode& node) {
  const Parsed<double> parsed = parseFiniteDouble(requireScalar(node, "a number").scalar());
  if (!parsed.value) failAt(node, parsed.problem);
  return *parsed.value;
}

std::int64_t configInteger(const ConfigNode& node) {
  const Parsed<std::int64_t> parsed = parseInteger(requireScalar(node, "an integer").scalar());
  if (!parsed.value) failAt(node, parsed.problem);
  return *parsed.value;
}

std::string configText(const ConfigNode& node) { return requireScalar(node, "a text value").scalar(); }

bool configFlag(const ConfigNode& node) {
  const Parsed<bool> parsed = parseFlag(requireScalar(node, "true or false").scalar());
  if (!parsed.value) failAt(node, parsed.problem, "write true or false");
  return *parsed.value;
}

std::vector<double> configNumberList(const ConfigNode& node, std::size_t count) {
  if (!node.isSequence() || node.items().size() != count) {
    failAt(node, "expected a list of " + std::to_string(count) + " numbers");
  }
  std::vector<double> values;
  values.reserve(count);
  for (const auto& element : node.items()) values.push_back(configNumber(*element));
  return values;
}

double configQuantity(const ConfigNode& node, std::string_view si_unit) {
  if (!node.isScalar()) failAt(node, "expected a quantity such as '10 deg/h', in " + std::string(si_unit));
  return quantityText(node, node.scalar(), si_unit);
}

Eigen::Vector3d configVector3(const ConfigNode& node, std::string_view si_unit) {
  Eigen::Vector3d v;
  if (node.isMap()) {
    for (const auto& entry : node.entries()) {
      if (entry.key != "value" && entry.key != "unit") {
        throw ConfigError(entry.key_location, "3-vector: unknown key '" + entry.key + "'", "write {value: [x, y, z], unit: ...}");
      }
    }
    const ConfigNodePtr value = node.get("value");
    const ConfigNodePtr unit_node = node.get("unit");
    if (!value || !unit_node) failAt(node, "a 3-vector map needs 'value' and 'unit'", "write {value: [x, y, z], unit: ...}");
    const std::string unit = configText(*unit_node);
    auto element = [&](const ConfigNode& e) {
      return quantityText(e, requireScalar(e, "a number").scalar() + " " + unit, si_unit);
    };
    if (value->isScalar()) return Eigen::Vector3d::Constant(element(*value));
    if (!value->isSequence() || value->items().size() != 3) failAt(*value, "expected a sequence of 3 numbers");
    for (int i = 0; i < 3; ++i) v(i) = element(*value->items()[static_cast<std::size_t>(i)]);
    return v;
  }
  if (!node.isSequence() || node.items().size() != 3) {
    failAt(node, "expected a 3-vector: [x, y, z] or {value: [x, y, z], unit: ...}, in " + std::string(si_unit));
  }
  for (int i = 0; i < 3; ++i) v(i) = configQuantity(*node.items()[static_cast<std::size_t>(i)], si_unit);
  return v;
}

ConfigMap::ConfigMap(ConfigNodePtr node, std::string what) : node_(std::move(node)), what_(std::move(what)) {
  if (!node_) throw ConfigError(SourceLocation{}, what_ + " is missing");
  if (!node_->isMap()) failAt(*node_, what_ + " must be a YAML map (key: value lines), got a " + node_->kindName());
  const auto& entries = node_->entries();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (entries[j].key == entries[i].key) {
        throw ConfigError(entries[i].key_location, what_ + ": key '" + entries[i].key + "' appears twice",
                          "the first is at " + entries[j].key_location.str() + "; keep one");
      }
    }
  }
}

bool ConfigMap::has(const std::string& key) const { return node_->entry(key) != nullptr; }

const ConfigNodePtr& ConfigMap::required(const std::string& key) const {
  const ConfigNode::Entry* entry = node_->entry(key);
  if (!entry) failAt(*node_, what_ + ": missing required key '" + key + "'");
  return entry->value;
}

ConfigNodePtr ConfigMap::optional(const std::string& key) const { return node_->get(key); }

ConfigMap ConfigMap::map(const std::string& key) const { return ConfigMap(required(key), what_ + ": " + key); }

double ConfigMap::number(const std::string& key) const { return configNumber(*required(key)); }
double ConfigMap::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

std::int64_t ConfigMap::integer(const std::string& key) const { return configInteger(*required(key)); }
std::int64_t ConfigMap::integer(const std::string& key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}

std::string ConfigMap::text(const std::string& key) const { return configText(*required(key)); }
std::string ConfigMap::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

bool ConfigMap::flag(const std::string& key, bool fallback) const {
  return has(key) ? configFlag(*required(key)) : fallback;
}

double ConfigMap::quantity(const std::string& key, std::string_view si_unit) const {
  return configQuantity(*required(key), si_unit);
}
double ConfigMap::quantity(const std::string& key, std::string_view si_unit, double fallback) const {
  return has(key) ? quantity(key, si_unit) : fallback;
}

Eigen::Vector3d ConfigMap::vector3(const std::string& key, std::string_view si_unit) const {
  return configVector3(*required(key), si_unit);
}
Eigen::Vector3d ConfigMap::vector3(const std::string& key, std::string_view si_unit,
                                   const Eigen::Vector3d& fallback) const {
  return has(key) ? vector3(key, si_unit) : fallback;
}

const std::vector<ConfigNodePtr>& ConfigMap::sequence(const std::string& key, bool allow_empty) const {
  const ConfigNodePtr& node = required(key);
  if (!node->isSequence()) failAt(*node, what_ + ": " + key + " must be a list, got a " + node->kindName());
  if (!allow_empty && node->items().empty()) failAt(*node, what_ + ": " + key + " must not be empty");
  return node->items();
}

void ConfigMap::rejectUnknownKeys(std::initializer_list<std::string_view> known) const {
  for (const auto& entry : node_->entries()) {
    bool is_known = false;
    for (const auto candidate : known) is_known = is_known || candidate == entry.key;
    if (!is_known) {
      std::vector<std::string> names(known.begin(), known.end());
      const std::string near = closestMatch(entry.key, names);
      throw ConfigError(entry.key_location, what_ + ": unknown key '" + entry.key + "'",
                        (near.empty() ? std::string() : "did you mean '" + near + "'? ") + "known keys: " +
                            knownKeyList(known));
    }
  }
}

void ConfigMap::fail(const ConfigNodePtr& at, std::string message, std::string hint) const {
  failAt(at ? *at : *node_, std::move(message), std::move(hint));
}

void ConfigMap::failAtKey(const std::string& key, std::string message, std::string hint) const {
  fail(optional(key), std::move(message), std::move(hint));
}

std::string ConfigMap::source() const {
  const auto& file = node_->location().file;
  return file ? *file : std::string();
}

}  // namespace imanav
