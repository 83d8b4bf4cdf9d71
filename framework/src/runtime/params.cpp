#include "imanav/runtime/params.hpp"

#include <cerrno>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "imanav/base/number_text.hpp"
#include "imanav/base/units.hpp"

namespace imanav {

std::string_view paramTypeName(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::DoubleList: return "list of double";
    case ParamType::IntList: return "list of int";
    case ParamType::StringList: return "list of string";
    case ParamType::Map: return "map";
  }
  return "?";
}

namespace {
std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
}  // namespace

std::string formatParamValue(const ParamValue& v) {
  struct Visitor {
    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return number(d); }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const std::vector<double>& l) const {
      std::string out = "[";
      for (std::size_t i = 0; i < l.size(); ++i) out += (i ? ", " : "") + number(l[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<std::int64_t>& l) const {
      std::string out = "[";
      for (std::size_t i = 0; i < l.size(); ++i) out += (i ? ", " : "") + std::to_string(l[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string out = "[";
      for (std::size_t i = 0; i < l.size(); ++i) out += (i ? ", " : "") + l[i];
      return out + "]";
    }
    std::string operator()(const ConfigNodePtr& n) const { return n ? "{...}" : "{}"; }
  };
  return std::visit(Visitor{}, v);
}

std::string ParamSpec::rangeText() const {
  if (!min && !max) return {};
  // Appended, not "[" + std::string&&: GCC 12 warns falsely (-Wrestrict,
  // GCC bug 105329) inside the inlined insert of that operator+.
  std::string out = "[";
  out.append(min ? number(*min) : std::string("-inf")).append(", ");
  out.append(max ? number(*max) : std::string("inf")).append("]");
  if (!unit.empty()) out += " " + unit;
  return out;
}

ParamSpec& ParamSchema::add(std::string name, ParamType type) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  specs_.push_back(std::move(spec));
  return specs_.back();
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> ParamSchema::names() const {
  std::vector<std::string> out;
  for (const auto& s : specs_) out.push_back(s.name);
  return out;
}

bool ParamSet::has(const std::string& name) const {
  auto it = items_.find(name);
  return it != items_.end() && !std::holds_alternative<std::monostate>(it->second.value);
}

const ParamSet::Item& ParamSet::item(const std::string& name) const {
  auto it = items_.find(name);
  if (it == items_.end()) throw std::out_of_range("parameter '" + name + "' is not in the schema");
  return it->second;
}

template <class T>
static const T& typed(const ParamSet::Item& item, const std::string& name) {
  if (const T* v = std::get_if<T>(&item.value)) return *v;
  throw std::out_of_range("parameter '" + name + "' has no value of the requested type");
}

bool ParamSet::flag(const std::string& name) const { return typed<bool>(item(name), name); }
std::int64_t ParamSet::integer(const std::string& name) const { return typed<std::int64_t>(item(name), name); }
double ParamSet::real(const std::string& name) const { return typed<double>(item(name), name); }
const std::string& ParamSet::text(const std::string& name) const { return typed<std::string>(item(name), name); }
const std::vector<double>& ParamSet::reals(const std::string& name) const {
  return typed<std::vector<double>>(item(name), name);
}
const std::vector<std::int64_t>& ParamSet::integers(const std::string& name) const {
  return typed<std::vector<std::int64_t>>(item(name), name);
}
const std::vector<std::string>& ParamSet::texts(const std::string& name) const {
  return typed<std::vector<std::string>>(item(name), name);
}
ConfigNodePtr ParamSet::map(const std::string& name) const {
  auto it = items_.find(name);
  if (it == items_.end()) return nullptr;
  if (const auto* v = std::get_if<ConfigNodePtr>(&it->second.value)) return *v;
  return nullptr;
}
SourceLocation ParamSet::where(const std::string& name) const {
  auto it = items_.find(name);
  return it == items_.end() ? SourceLocation{} : it->second.where;
}

void ParamSet::set(const std::string& name, ParamValue v, SourceLocation where, bool is_default) {
  items_[name] = Item{std::move(v), std::move(where), is_default};
}

namespace {

bool parseInt(const std::string& s, std::int64_t& out) {
  const Parsed<std::int64_t> parsed = parseInteger(s);
  if (parsed.value) out = *parsed.value;
  return parsed.value.has_value();
}

bool parseBool(const std::string& s, bool& out) {
  const Parsed<bool> parsed = parseFlag(s);
  if (parsed.value) out = *parsed.value;
  return parsed.value.has_value();
}

struct Converter {
  const ParamSpec& spec;
  IssueList& issues;
  const std::string& owner;

  void mistyped(const ConfigNodePtr& n, const std::string& what) const {
    issues.add(n->location(),
               "parameter '" + spec.name + "' of " + owner + " expects " + what + ", got " +
                   (n->isScalar() ? "'" + n->scalar() + "'" : "a " + n->kindName()),
               spec.doc.empty() ? std::string("fix the value's type")
                                : spec.name + ": " + spec.doc);
  }

  bool checkRange(const ConfigNodePtr& n, double v) const {
    if (!std::isfinite(v)) {
      issues.add(n->location(), "parameter '" + spec.name + "' of " + owner + " is not finite",
                 "give a finite number");
      return false;
    }
    if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
      issues.add(n->location(),
                 "parameter '" + spec.name + "' of " + owner + " is out of range: " + number(v) +
                     (spec.unit.empty() ? "" : " " + spec.unit),
                 "allowed range is " + spec.rangeText());
      return false;
    }
    return true;
  }

  bool toDouble(const ConfigNodePtr& n, double& out) const {
    if (!n->isScalar()) return mistyped(n, "a number"), false;
    const std::string& s = n->scalar();
    try {
      out = units::parseQuantity(s, spec.unit.empty() ? "1" : spec.unit);
    } catch (const std::exception& e) {
      issues.add(n->location(),
                 "parameter '" + spec.name + "' of " + owner + ": cannot read '" + s +
                     "' as a quantity in " + (spec.unit.empty() ? std::string("1") : spec.unit),
                 e.what());
      return false;
    }
    return true;
  }

  bool toInt(const ConfigNodePtr& n, std::int64_t& out) const {
    if (!n->isScalar() || !parseInt(n->scalar(), out)) return mistyped(n, "an integer"), false;
    return true;
  }

  ParamValue operator()(const ConfigNodePtr& n) const {
    switch (spec.type) {
      case ParamType::Bool: {
        bool b = false;
        if (!n->isScalar() || !parseBool(n->scalar(), b)) return mistyped(n, "true or false"), ParamValue{};
        return b;
      }
      case ParamType::Int: {
        std::int64_t i = 0;
        if (!toInt(n, i) || !checkRange(n, static_cast<double>(i))) return {};
        return i;
      }
      case ParamType::Double: {
        double d = 0;
        if (!toDouble(n, d) || !checkRange(n, d)) return {};
        return d;
      }
      case ParamType::String: {
        if (!n->isScalar()) return mistyped(n, "a string"), ParamValue{};
        if (!spec.choices.empty() &&
            std::find(spec.choices.begin(), spec.choices.end(), n->scalar()) == spec.choices.end()) {
          std::string list;
          for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
          const std::string near = closestMatch(n->scalar(), spec.choices);
          issues.add(n->location(),
                     "parameter '" + spec.name + "' of " + owner + " has no choice '" + n->scalar() + "'",
                     (near.empty() ? "" : "did you mean '" + near + "'? ") + "choices: " + list);
          return {};
        }
        return n->scalar();
      }
      case ParamType::DoubleList: {
        if (!n->isSequence()) return mistyped(n, "a list of numbers"), ParamValue{};
        std::vector<double> out;
        for (const auto& item : n->items()) {
          double d = 0;
          if (!toDouble(item, d) || !checkRange(item, d)) return {};
          out.push_back(d);
        }
        return out;
      }
      case ParamType::IntList: {
        if (!n->isSequence()) return mistyped(n, "a list of integers"), ParamValue{};
        std::vector<std::int64_t> out;
        for (const auto& item : n->items()) {
          std::int64_t i = 0;
          if (!toInt(item, i) || !checkRange(item, static_cast<double>(i))) return {};
          out.push_back(i);
        }
        return out;
      }
      case ParamType::StringList: {
        if (!n->isSequence()) return mistyped(n, "a list of strings"), ParamValue{};
        std::vector<std::string> out;
        for (const auto& item : n->items()) {
          if (!item->isScalar()) return mistyped(item, "a string"), ParamValue{};
          out.push_back(item->scalar());
        }
        return out;
      }
      case ParamType::Map:
        if (!n->isMap() && !n->isNull()) return mistyped(n, "a map"), ParamValue{};
        return n;
    }
    return {};
  }
};

}  // namespace

ParamSet validateParams(const ParamSchema& schema, const ConfigNodePtr& params,
                        const SourceLocation& owner_location, const std::string& owner,
                        IssueList& issues) {
  ParamSet out;
  if (params && !params->isMap() && !params->isNull()) {
    issues.add(params->location(), "params of " + owner + " must be a map, got a " + params->kindName(),
               "write `params: {name: value, ...}`");
    return out;
  }
  std::map<std::string, SourceLocation> seen;
  if (params && params->isMap()) {
    for (const auto& e : params->entries()) {
      if (auto prev = seen.find(e.key); prev != seen.end()) {
        issues.add(e.key_location, "parameter '" + e.key + "' of " + owner + " is given twice",
                   "first given at " + prev->second.str());
        continue;
      }
      seen[e.key] = e.key_location;
      const ParamSpec* spec = schema.find(e.key);
      if (!spec) {
        const std::string near = closestMatch(e.key, schema.names());
        std::string list;
        for (const auto& n : schema.names()) list += (list.empty() ? "" : ", ") + n;
        issues.add(e.key_location, "unknown parameter '" + e.key + "' for " + owner,
                   (near.empty() ? "" : "did you mean '" + near + "'? ") +
                       (list.empty() ? std::string("this plugin takes no parameters")
                                     : "known parameters: " + list));
        continue;
      }
      ParamValue v = Converter{*spec, issues, owner}(e.value);
      if (!std::holds_alternative<std::monostate>(v)) out.set(e.key, std::move(v), e.value->location());
    }
  }
  for (const auto& spec : schema.specs()) {
    if (seen.count(spec.name)) continue;
    if (spec.required) {
      issues.add(params && params->isMap() ? params->location() : owner_location,
                 "missing required parameter '" + spec.name + "' for " + owner,
                 "add `" + spec.name + ": <" + std::string(paramTypeName(spec.type)) + ">`" +
                     (spec.doc.empty() ? "" : " (" + spec.doc + ")"));
      continue;
    }
    out.set(spec.name, spec.default_value, owner_location, true);
  }
  return out;
}

}  // namespace imanav
