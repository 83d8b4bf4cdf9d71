#include "imanav/conformance/descriptor_checks.hpp"

#include <cmath>
#include <set>

namespace imanav::conformance {

bool isIdentifier(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

namespace {

bool defaultHasType(const ParamValue& v, ParamType t) {
  switch (t) {
    case ParamType::Bool: return std::holds_alternative<bool>(v);
    case ParamType::Int: return std::holds_alternative<std::int64_t>(v);
    case ParamType::Double: return std::holds_alternative<double>(v);
    case ParamType::String: return std::holds_alternative<std::string>(v);
    case ParamType::DoubleList: return std::holds_alternative<std::vector<double>>(v);
    case ParamType::IntList: return std::holds_alternative<std::vector<std::int64_t>>(v);
    case ParamType::StringList: return std::holds_alternative<std::vector<std::string>>(v);
    case ParamType::Map: return std::holds_alternative<ConfigNodePtr>(v);
  }
  return false;
}

bool isNumeric(ParamType t) {
  return t == ParamType::Int || t == ParamType::Double || t == ParamType::DoubleList || t == ParamType::IntList;
}

// The numbers a default holds (for the range check).
std::vector<double> numbers(const ParamValue& v) {
  if (const auto* i = std::get_if<std::int64_t>(&v)) return {static_cast<double>(*i)};
  if (const auto* d = std::get_if<double>(&v)) return {*d};
  if (const auto* l = std::get_if<std::vector<double>>(&v)) return *l;
  if (const auto* l = std::get_if<std::vector<std::int64_t>>(&v)) return {l->begin(), l->end()};
  return {};
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void portIssues(const PluginDescriptor& d, std::vector<std::string>& out) {
  const bool node_kind = d.kind == PluginKind::Source || d.kind == PluginKind::Fusion || d.kind == PluginKind::Sink;
  if (!node_kind) {
    if (!d.ports.empty()) out.push_back("a " + std::string(pluginKindName(d.kind)) + " plugin declares ports");
    return;
  }
  int inputs = 0, outputs = 0;
  std::set<std::string> seen[2];
  for (const auto& p : d.ports) {
    const bool is_in = p.direction == PortDirection::Input;
    (is_in ? inputs : outputs)++;
    const std::string what = std::string(is_in ? "input" : "output") + " port '" + p.name + "'";
    if (!isIdentifier(p.name)) out.push_back(what + ": name is not [a-z0-9_]+");
    if (!seen[is_in].insert(p.name).second) out.push_back(what + " is declared twice");
    if (p.doc.empty()) out.push_back(what + " has no doc");
    if (static_cast<int>(p.type) >= kMessageTypeCount) {
      out.push_back(what + " has an unknown message type");
    }
    if (!p.answers.empty()) {
      bool found = false;
      for (const auto& q : d.ports) found = found || (q.direction == PortDirection::Input && q.name == p.answers);
      if (is_in) out.push_back(what + " answers '" + p.answers + "': only an output port answers an input");
      else if (!found) out.push_back(what + " answers '" + p.answers + "', which is not an input port");
    }
  }
  if (d.kind == PluginKind::Source && outputs == 0) out.push_back("a source declares no output port");
  if (d.kind == PluginKind::Source && inputs > 0) out.push_back("a source declares input ports");
  if (d.kind == PluginKind::Fusion && (inputs == 0 || outputs == 0)) {
    out.push_back("a fusion node needs at least one input and one output port");
  }
  if (d.kind == PluginKind::Sink && inputs == 0) out.push_back("a sink declares no input port");
}

}  // namespace

std::vector<std::string> paramSpecIssues(const ParamSpec& s) {
  std::vector<std::string> out;
  const std::string what = "parameter '" + s.name + "'";
  if (!isIdentifier(s.name)) out.push_back(what + ": name is not [a-z0-9_]+");
  if (s.doc.empty()) out.push_back(what + " has no doc");
  const bool has_default = !std::holds_alternative<std::monostate>(s.default_value);
  if (has_default && !defaultHasType(s.default_value, s.type)) {
    out.push_back(what + " is declared " + std::string(paramTypeName(s.type)) + " but its default is not");
  }
  if (has_default && s.required) out.push_back(what + " is required yet has a default");
  if ((s.min || s.max) && !isNumeric(s.type)) out.push_back(what + " has a range but is not numeric");
  if (s.min && s.max && !(*s.min <= *s.max)) out.push_back(what + " has an empty range " + s.rangeText());
  if ((s.min && !std::isfinite(*s.min)) || (s.max && !std::isfinite(*s.max))) {
    out.push_back(what + " has a non-finite range bound");
  }
  if (has_default && defaultHasType(s.default_value, s.type)) {
    for (double v : numbers(s.default_value)) {
      if (!std::isfinite(v) || (s.min && v < *s.min) || (s.max && v > *s.max)) {
        out.push_back(what + " default " + num(v) + " is outside its own range " + s.rangeText());
      }
    }
  }
  if (!s.choices.empty()) {
    if (s.type != ParamType::String) out.push_back(what + " has choices but is not a string");
    std::set<std::string> seen;
    for (const auto& c : s.choices) {
      if (c.empty()) out.push_back(what + " has an empty choice");
      if (!seen.insert(c).second) out.push_back(what + " lists choice '" + c + "' twice");
    }
    const auto* def = std::get_if<std::string>(&s.default_value);
    if (def && !seen.count(*def)) out.push_back(what + " default '" + *def + "' is not one of its choices");
  }
  return out;
}

std::vector<std::string> descriptorIssues(const PluginDescriptor& d) {
  std::vector<std::string> out;
  if (!isIdentifier(d.name)) out.push_back("name '" + d.name + "' is not [a-z0-9_]+");
  if (d.version.empty()) out.push_back("no version");
  if (d.summary.empty()) out.push_back("no summary");
  if (d.abi_version != kAbiVersion) out.push_back("descriptor ABI version differs from the framework's");
  switch (d.kind) {
    case PluginKind::Filter:
      if (!d.create_filter) out.push_back("a filter plugin has no create_filter");
      if (d.create_node) out.push_back("a filter plugin sets create_node");
      break;
    case PluginKind::Source:
    case PluginKind::Fusion:
    case PluginKind::Sink:
      if (!d.create_node) out.push_back("a node plugin has no create_node");
      if (d.create_filter) out.push_back("a node plugin sets create_filter");
      break;
    case PluginKind::Tool:
      if (d.create_filter) out.push_back("a tool plugin sets create_filter");
      break;
  }
  portIssues(d, out);
  std::set<std::string> names;
  for (const auto& s : d.params.specs()) {
    if (!names.insert(s.name).second) out.push_back("parameter '" + s.name + "' is declared twice");
    for (auto& i : paramSpecIssues(s)) out.push_back(std::move(i));
  }
  return out;
}

}  // namespace imanav::conformance
