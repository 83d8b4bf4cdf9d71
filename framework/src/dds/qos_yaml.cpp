#include <algorithm>
#include <cstdint>
#include <cmath>
#include <vector>

#include "imanav/base/number_text.hpp"
#include "imanav/base/units.hpp"
#include "imanav/dds/qos.hpp"

namespace imanav::dds {

namespace {

const std::vector<std::string> kKeys = {"preset", "reliability", "history", "depth",
                                        "durability", "deadline", "liveliness_lease"};

std::string list(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

std::string got(const ConfigNode& n) { return n.isScalar() ? "'" + n.scalar() + "'" : "a " + n.kindName(); }

// One of `choices`, or an issue with a "did you mean" hint.
bool choice(const ConfigNode& n, const std::string& what, const std::vector<std::string>& choices,
            IssueList& issues, std::string& out) {
  if (n.isScalar()) {
    for (const auto& c : choices) {
      if (n.scalar() == c) return out = c, true;
    }
  }
  const std::string near = n.isScalar() ? closestMatch(n.scalar(), choices) : std::string();
  issues.add(n.location(), what + " must be one of " + list(choices) + ", got " + got(n),
             (near.empty() ? "" : "did you mean '" + near + "'? ") + "choices: " + list(choices));
  return false;
}

bool preset(const ConfigNode& n, const std::string& owner, IssueList& issues, QosSpec& out) {
  std::string name;
  if (!choice(n, owner + ": the preset", {"replay", "realtime"}, issues, name)) return false;
  out = name == "replay" ? QosSpec::replay() : QosSpec::realtime();
  return true;
}

bool duration(const ConfigNode& n, const std::string& what, IssueList& issues, double& out) {
  if (!n.isScalar()) {
    issues.add(n.location(), what + " must be a duration, got a " + n.kindName(),
               "write a duration such as \"200 ms\" or \"1 s\" (0: none)");
    return false;
  }
  double v = 0;
  if (n.scalar() != "none") {
    try {
      v = units::parseQuantity(n.scalar(), "s");
    } catch (const std::exception& e) {
      issues.add(n.location(), what + ": cannot read '" + n.scalar() + "' as a duration", e.what());
      return false;
    }
  }
  if (!std::isfinite(v) || v < 0 || v > kMaxQosDuration) {
    issues.add(n.location(), what + " is out of range: '" + n.scalar() + "'",
               "allowed range is [0, 86400] s; 0 means none");
    return false;
  }
  out = v;
  return true;
}

bool depth(const ConfigNode& n, const std::string& what, IssueList& issues, int& out) {
  const Parsed<std::int64_t> parsed = n.isScalar() ? parseInteger(n.scalar()) : Parsed<std::int64_t>{};
  const std::int64_t v = parsed.value.value_or(0);
  if (!parsed.value || v < 1 || v > kMaxQosDepth) {
    issues.add(n.location(), what + " must be an integer in [1, " + std::to_string(kMaxQosDepth) + "], got " + got(n),
               "depth is the number of samples kept per writer with history: keep_last");
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

}  // namespace

QosSpec parseQos(const ConfigNode& node, const std::string& owner, IssueList& issues) {
  QosSpec q = QosSpec::replay();
  if (node.isScalar()) {
    preset(node, owner, issues, q);
    return q;
  }
  if (!node.isMap()) {
    issues.add(node.location(), owner + " must be a preset name or a map, got a " + node.kindName(),
               "write `qos: replay`, `qos: realtime` or `qos: {reliability: ..., history: ..., depth: ...}`");
    return q;
  }
  std::vector<std::string> seen;
  for (const auto& e : node.entries()) {
    if (std::find(seen.begin(), seen.end(), e.key) != seen.end()) {
      issues.add(e.key_location, owner + ": key '" + e.key + "' is given twice", "keep one of them");
    }
    seen.push_back(e.key);
    if (std::find(kKeys.begin(), kKeys.end(), e.key) == kKeys.end()) {
      const std::string near = closestMatch(e.key, kKeys);
      issues.add(e.key_location, owner + ": unknown key '" + e.key + "'",
                 (near.empty() ? "" : "did you mean '" + near + "'? ") + "known keys: " + list(kKeys));
    }
  }
  if (const auto* e = node.entry("preset")) preset(*e->value, owner, issues, q);
  const ConfigNode* history_node = nullptr;
  for (const auto& e : node.entries()) {
    const ConfigNode& v = *e.value;
    const std::string what = owner + ": " + e.key;
    std::string c;
    if (e.key == "reliability") {
      if (choice(v, what, {"reliable", "best_effort"}, issues, c))
        q.reliability = c == "reliable" ? Reliability::Reliable : Reliability::BestEffort;
    } else if (e.key == "history") {
      history_node = &v;
      if (choice(v, what, {"keep_all", "keep_last"}, issues, c))
        q.history = c == "keep_all" ? History::KeepAll : History::KeepLast;
    } else if (e.key == "depth") {
      depth(v, what, issues, q.depth);
    } else if (e.key == "durability") {
      if (choice(v, what, {"volatile", "transient_local"}, issues, c))
        q.durability = c == "volatile" ? Durability::Volatile : Durability::TransientLocal;
    } else if (e.key == "deadline") {
      duration(v, what, issues, q.deadline_s);
    } else if (e.key == "liveliness_lease") {
      duration(v, what, issues, q.liveliness_lease_s);
    }
  }
  if (const auto* e = node.entry("depth"); e && q.history == History::KeepAll) {
    issues.add(e->key_location, owner + ": depth is given but history is keep_all",
               history_node ? "depth only applies to history: keep_last; remove depth or write history: keep_last"
                            : "depth only applies to history: keep_last (the default here is keep_all); "
                              "add history: keep_last or use preset: realtime");
  }
  return q;
}

QosSpec parseQos(const ConfigNode& node, const std::string& owner) {
  IssueList issues;
  QosSpec q = parseQos(node, owner, issues);
  issues.throwIfAny();
  return q;
}

}  // namespace imanav::dds
