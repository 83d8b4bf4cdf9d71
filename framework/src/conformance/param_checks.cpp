#include "param_checks.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

namespace imanav::conformance::detail {

namespace {

const std::shared_ptr<const std::string> kProbeFile = std::make_shared<const std::string>("<conformance probe>");
const std::string kUnknownKey = "conformance_unknown_parameter";
const std::string kUnknownChoice = "conformance_no_such_choice";

SourceLocation at(int line) { return SourceLocation{kProbeFile, line, 1}; }

std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Probe {
  std::string name;
  std::string shown;  // value as reported
  ConfigNodePtr value;
};

ConfigNodePtr scalar(const std::string& text, int line) { return ConfigNode::makeScalar(text, at(line)); }

ConfigNodePtr sequence(const std::vector<std::string>& items, int line) {
  auto seq = ConfigNode::makeSequence(at(line));
  for (const auto& i : items) seq->append(scalar(i, line));
  return seq;
}

// The value of `v` as a YAML node at `line`; null for maps and unset values.
ConfigNodePtr toNode(const ParamValue& v, int line) {
  struct Visitor {
    int line;
    ConfigNodePtr operator()(std::monostate) const { return nullptr; }
    ConfigNodePtr operator()(bool b) const { return scalar(b ? "true" : "false", line); }
    ConfigNodePtr operator()(std::int64_t i) const { return scalar(std::to_string(i), line); }
    ConfigNodePtr operator()(double d) const { return scalar(exact(d), line); }
    ConfigNodePtr operator()(const std::string& s) const { return ConfigNode::makeScalar(s, at(line), true); }
    ConfigNodePtr operator()(const std::vector<double>& l) const {
      std::vector<std::string> t;
      for (double d : l) t.push_back(exact(d));
      return sequence(t, line);
    }
    ConfigNodePtr operator()(const std::vector<std::int64_t>& l) const {
      std::vector<std::string> t;
      for (auto i : l) t.push_back(std::to_string(i));
      return sequence(t, line);
    }
    ConfigNodePtr operator()(const std::vector<std::string>& l) const { return sequence(l, line); }
    ConfigNodePtr operator()(const ConfigNodePtr&) const { return nullptr; }
  };
  return std::visit(Visitor{line}, v);
}

// Validates `given` with `key: value` laid over it; returns the issues
// located at `line` of the probe file.
std::vector<ConfigIssue> probe(const PluginDescriptor& d, const ConfigNodePtr& given, const std::string& key,
                               const ConfigNodePtr& value, int line) {
  auto overlay = ConfigNode::makeMap(at(line));
  overlay->set(key, value, at(line));
  const ConfigNodePtr params = given ? ConfigNode::merge(given, overlay) : overlay;
  IssueList issues;
  validateParams(d.params, params, at(0), "plugin '" + d.name + "'", issues);
  std::vector<ConfigIssue> out;
  for (const auto& i : issues.issues()) {
    if (i.where.file == kProbeFile && i.where.line == line) out.push_back(i);
  }
  return out;
}

CheckLine line(const PluginDescriptor& d, const char* check, long bad, long probes, const std::string& measure,
               std::string detail) {
  CheckLine l;
  l.plugin = d.name;
  l.check = check;
  l.pass = bad == 0;
  l.measured = static_cast<double>(bad);
  l.threshold = 0;
  l.measure = measure;
  l.bound = "= 0 of " + std::to_string(probes);
  l.detail = std::move(detail);
  return l;
}

void note(std::string& list, const std::string& what) {
  if (list.size() < 400) list += (list.empty() ? "" : "; ") + what;
}

CheckLine unknownRejected(const PluginDescriptor& d, const ConfigNodePtr& given) {
  const auto issues = probe(d, given, kUnknownKey, scalar("1", 1), 1);
  bool named = false;
  for (const auto& i : issues) named = named || i.message.find(kUnknownKey) != std::string::npos;
  return line(d, "params_unknown_rejected", named ? 0 : 1, 1, "accepted",
              named ? "'" + kUnknownKey + ": 1' refused at its own line: " + issues.front().message
                    : "'" + kUnknownKey + ": 1' was not refused with an error located at its key");
}

CheckLine defaultsApplied(const PluginDescriptor& d, const ConfigNodePtr& given) {
  IssueList issues;
  const ParamSet set = validateParams(d.params, given, at(0), "plugin '" + d.name + "'", issues);
  long bad = 0, probes = 0;
  std::string problems;
  int next_line = 10;
  for (const auto& spec : d.params.specs()) {
    const bool in_given = given && given->isMap() && given->get(spec.name);
    if (spec.required || in_given) continue;
    ++probes;
    const auto it = set.items().find(spec.name);
    if (it == set.items().end() || !it->second.is_default || !(it->second.value == spec.default_value)) {
      ++bad;
      note(problems, spec.name + " not set to its default when absent");
      continue;
    }
    const ConfigNodePtr explicit_default = toNode(spec.default_value, next_line);
    if (!explicit_default) continue;
    const auto refused = probe(d, given, spec.name, explicit_default, next_line++);
    if (!refused.empty()) {
      ++bad;
      note(problems, spec.name + ": its own default " + formatParamValue(spec.default_value) +
                         " is refused when given explicitly (" + refused.front().message + ")");
    }
  }
  return line(d, "params_defaults_applied", bad, probes, "wrong",
              problems.empty() ? "every absent parameter takes its default, and the default validates" : problems);
}

// Values just outside [min, max] of a numeric parameter, as YAML text.
std::vector<std::string> outsideValues(const ParamSpec& s) {
  std::vector<std::string> out;
  const bool integral = s.type == ParamType::Int || s.type == ParamType::IntList;
  auto add = [&](double v) {
    if (!integral) return out.push_back(exact(v));
    if (std::fabs(v) < 9e18) out.push_back(std::to_string(static_cast<std::int64_t>(v)));
  };
  if (s.min) add(integral ? std::ceil(*s.min) - 1 : *s.min - 1e-6 * std::max(1.0, std::fabs(*s.min)));
  if (s.max) add(integral ? std::floor(*s.max) + 1 : *s.max + 1e-6 * std::max(1.0, std::fabs(*s.max)));
  return out;
}

CheckLine outOfRangeRefused(const PluginDescriptor& d, const ConfigNodePtr& given) {
  long bad = 0, probes = 0;
  std::string problems;
  int next_line = 1000;
  for (const auto& spec : d.params.specs()) {
    const bool list = spec.type == ParamType::DoubleList || spec.type == ParamType::IntList;
    if (!list && spec.type != ParamType::Double && spec.type != ParamType::Int) continue;
    for (const auto& v : outsideValues(spec)) {
      ++probes;
      const int l = next_line++;
      const ConfigNodePtr value = list ? sequence({v}, l) : scalar(v, l);
      if (probe(d, given, spec.name, value, l).empty()) {
        ++bad;
        note(problems, spec.name + " = " + v + " accepted, outside " + spec.rangeText());
      }
    }
  }
  return line(d, "params_out_of_range_refused", bad, probes, "accepted",
              probes == 0 ? "no ranged parameters" : problems.empty() ? "every value just outside a range refused" : problems);
}

CheckLine unknownChoiceRefused(const PluginDescriptor& d, const ConfigNodePtr& given) {
  long bad = 0, probes = 0;
  std::string problems;
  int next_line = 2000;
  for (const auto& spec : d.params.specs()) {
    if (spec.choices.empty()) continue;
    ++probes;
    const int l = next_line++;
    if (probe(d, given, spec.name, scalar(kUnknownChoice, l), l).empty()) {
      ++bad;
      note(problems, spec.name + " accepted '" + kUnknownChoice + "'");
    }
  }
  return line(d, "params_unknown_choice_refused", bad, probes, "accepted",
              probes == 0 ? "no parameters with choices" : problems.empty() ? "unknown choices refused" : problems);
}

}  // namespace

std::vector<CheckLine> paramSchemaChecks(const PluginDescriptor& d, const ConfigNodePtr& given) {
  return {unknownRejected(d, given), defaultsApplied(d, given), outOfRangeRefused(d, given),
          unknownChoiceRefused(d, given)};
}

}  // namespace imanav::conformance::detail
