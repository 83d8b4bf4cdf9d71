#pragma once
// Typed parameter schemas: type, SI unit, default, range, choices and a
// one-line doc in one place. The schema drives validation of the YAML,
// the `imanav plugins` listing and docs/plugins.md alike.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "imanav/base/config_node.hpp"

namespace imanav {

enum class ParamType { Bool, Int, Double, String, DoubleList, IntList, StringList, Map };

std::string_view paramTypeName(ParamType t);

using ParamValue = std::variant<std::monostate, bool, std::int64_t, double, std::string,
                                std::vector<double>, std::vector<std::int64_t>,
                                std::vector<std::string>, ConfigNodePtr>;

std::string formatParamValue(const ParamValue& v);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string unit;  // SI unit the code uses; YAML may give other units ("10 deg/h")
  ParamValue default_value;
  bool required = false;
  std::optional<double> min;
  std::optional<double> max;
  std::vector<std::string> choices;  // for String
  std::string doc;

  ParamSpec& def(ParamValue v) { default_value = std::move(v); return *this; }
  ParamSpec& req() { required = true; return *this; }
  ParamSpec& in(double lo, double hi) { min = lo; max = hi; return *this; }
  ParamSpec& atLeast(double lo) { min = lo; return *this; }
  ParamSpec& atMost(double hi) { max = hi; return *this; }
  ParamSpec& si(std::string u) { unit = std::move(u); return *this; }
  ParamSpec& oneOf(std::vector<std::string> c) { choices = std::move(c); return *this; }
  ParamSpec& help(std::string d) { doc = std::move(d); return *this; }

  std::string rangeText() const;  // "[0, 1] rad" or ""
};

class ParamSchema {
 public:
  ParamSpec& add(std::string name, ParamType type);
  ParamSpec& flag(std::string name) { return add(std::move(name), ParamType::Bool); }
  ParamSpec& integer(std::string name) { return add(std::move(name), ParamType::Int); }
  ParamSpec& real(std::string name) { return add(std::move(name), ParamType::Double); }
  ParamSpec& text(std::string name) { return add(std::move(name), ParamType::String); }
  ParamSpec& reals(std::string name) { return add(std::move(name), ParamType::DoubleList); }
  ParamSpec& integers(std::string name) { return add(std::move(name), ParamType::IntList); }
  ParamSpec& texts(std::string name) { return add(std::move(name), ParamType::StringList); }
  ParamSpec& map(std::string name) { return add(std::move(name), ParamType::Map); }

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<ParamSpec> specs_;
};

// Validated parameter values, each with the location it came from.
class ParamSet {
 public:
  struct Item {
    ParamValue value;
    SourceLocation where;
    bool is_default = false;
  };

  bool has(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  double real(const std::string& name) const;
  const std::string& text(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;
  const std::vector<std::int64_t>& integers(const std::string& name) const;
  const std::vector<std::string>& texts(const std::string& name) const;
  ConfigNodePtr map(const std::string& name) const;  // null when absent
  SourceLocation where(const std::string& name) const;

  void set(const std::string& name, ParamValue v, SourceLocation where, bool is_default = false);
  const std::map<std::string, Item>& items() const { return items_; }

 private:
  const Item& item(const std::string& name) const;
  std::map<std::string, Item> items_;
};

// Checks `params` (a YAML map, or null for "none given") against `schema`:
// unknown, missing, mistyped and out-of-range parameters each add an issue
// located at the offending YAML. `owner` names the node or plugin in messages.
ParamSet validateParams(const ParamSchema& schema, const ConfigNodePtr& params,
                        const SourceLocation& owner_location, const std::string& owner,
                        IssueList& issues);

}  // namespace imanav
