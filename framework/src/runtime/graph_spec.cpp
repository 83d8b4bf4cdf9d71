#include "imanav/runtime/graph_spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <sstream>

#include "imanav/base/number_text.hpp"
#include "imanav/runtime/logging.hpp"

namespace imanav {

namespace fs = std::filesystem;

std::string Endpoint::str() const {
  std::string s = node + "." + port;
  // Appended, not "[" + std::string&&: GCC 12 warns falsely (-Wrestrict,
  // GCC bug 105329) inside the inlined insert of that operator+.
  if (index >= 0) s.append("[").append(std::to_string(index)).append("]");
  return s;
}

namespace {

const std::vector<std::string> kTopLevelKeys = {"graph", "include", "plugin_paths", "vars", "executor",
                                                "logging", "nodes", "connections", "disconnect", "processes"};
const std::vector<std::string> kNodeKeys = {"plugin", "count", "params", "log_level", "process", "thread"};
const std::vector<std::string> kExecutorKeys = {"type", "queue_capacity", "overflow", "realtime", "speed"};

std::string formatNumber(double v) {
  if (std::abs(v - std::round(v)) < 1e-9 && std::abs(v) < 9e15) return std::to_string(static_cast<long long>(std::llround(v)));
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// ---- includes -------------------------------------------------------------

// Included files merge key by key (the including file wins), except that the
// `connections` lists add up: included connections first.
ConfigNodePtr mergeGraphFiles(const ConfigNodePtr& base, const ConfigNodePtr& overlay) {
  ConfigNodePtr merged = ConfigNode::merge(base, overlay);
  const ConfigNode::Entry* a = base ? base->entry("connections") : nullptr;
  const ConfigNode::Entry* b = overlay->entry("connections");
  if (!a || !b || !a->value->isSequence() || !b->value->isSequence()) return merged;
  ConfigNodePtr all = ConfigNode::makeSequence(b->value->location());
  for (const auto& c : a->value->items()) all->append(c);
  for (const auto& c : b->value->items()) all->append(c);
  merged->erase("connections");
  merged->set("connections", all, b->key_location);
  return merged;
}

ConfigNodePtr loadWithIncludes(const std::string& path, std::vector<std::string>& stack) {
  const std::string canonical = fs::weakly_canonical(path).string();
  if (std::find(stack.begin(), stack.end(), canonical) != stack.end()) {
    SourceLocation where;
    where.file = std::make_shared<const std::string>(path);
    throw ConfigError(where, "include cycle: " + path + " includes itself (directly or indirectly)",
                      "remove one of the include entries");
  }
  stack.push_back(canonical);
  ConfigNodePtr doc = ConfigNode::loadFile(path);
  if (doc->isNull()) {
    // Empty, or comments only: what is missing is reported at its first line.
    SourceLocation start = doc->location();
    if (start.line == 0) start = SourceLocation::in(path, 1, 1);
    doc = ConfigNode::makeMap(start);
  }
  if (!doc->isMap()) throw ConfigError(doc->location(), "a graph file must be a YAML map", "start with `graph: NAME`");
  ConfigNodePtr merged;
  if (const auto* inc = doc->entry("include")) {
    std::vector<ConfigNodePtr> files;
    if (inc->value->isScalar()) files.push_back(inc->value);
    else if (inc->value->isSequence()) files = inc->value->items();
    else throw ConfigError(inc->value->location(), "include must be a file name or a list of file names");
    for (const auto& f : files) {
      if (!f->isScalar()) throw ConfigError(f->location(), "include entries must be file names");
      fs::path p = f->scalar();
      if (p.is_relative()) p = fs::path(path).parent_path() / p;
      std::error_code ec;
      if (!fs::exists(p, ec)) {
        throw ConfigError(f->location(), "included file '" + f->scalar() + "' not found (looked for " + p.string() + ")",
                          "include paths are relative to the including file");
      }
      if (!fs::is_regular_file(p, ec)) {
        throw ConfigError(f->location(), "included '" + f->scalar() + "' is not a regular file (" + p.string() + ")",
                          "include names a YAML file");
      }
      merged = mergeGraphFiles(merged, loadWithIncludes(p.string(), stack));
    }
    doc->erase("include");
  }
  stack.pop_back();
  return merged ? mergeGraphFiles(merged, doc) : doc;
}

// ---- overrides ------------------------------------------------------------

void applyOverride(ConfigNodePtr& root, const std::string& text, int index) {
  const std::string origin = "<command line --set #" + std::to_string(index + 1) + " '" + text + "'>";
  SourceLocation where;
  where.file = std::make_shared<const std::string>(origin);
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(where, "override must be KEY.PATH=VALUE", "e.g. --set nodes.ima.params.imu_count=8");
  }
  const std::string path = text.substr(0, eq);
  ConfigNodePtr value = ConfigNode::loadString(text.substr(eq + 1), origin);
  std::vector<std::string> parts;
  std::stringstream s(path);
  std::string part;
  while (std::getline(s, part, '.')) parts.push_back(part);
  ConfigNodePtr cur = root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    ConfigNodePtr next = cur->get(parts[i]);
    if (!next || !next->isMap()) {
      if (next && !next->isNull()) {
        throw ConfigError(where, "cannot set '" + path + "': '" + parts[i] + "' is a " + next->kindName() + ", not a map");
      }
      auto created = ConfigNode::makeMap(where);
      cur->erase(parts[i]);
      cur->set(parts[i], created, where);
      next = created;
    }
    cur = next;
  }
  cur->erase(parts.back());
  cur->set(parts.back(), value, where);
}

// ---- placeholders ---------------------------------------------------------

// Replaces every `${expr}` (vars) or, when `with_index`, every `{expr}` by its
// value. A scalar that is exactly one placeholder becomes the plain number.
std::string substitute(const std::string& text, const std::map<std::string, double>& vars, bool braces_only_dollar,
                       const SourceLocation& where) {
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t open = text.find(braces_only_dollar ? "${" : "{", pos);
    if (!braces_only_dollar) {
      // skip "${" occurrences here: they were handled in the vars pass
      while (open != std::string::npos && open > 0 && text[open - 1] == '$') open = text.find('{', open + 1);
    }
    if (open == std::string::npos) {
      out += text.substr(pos);
      break;
    }
    const std::size_t body = open + (braces_only_dollar ? 2 : 1);
    const std::size_t close = text.find('}', body);
    if (close == std::string::npos) throw ConfigError(where, "unterminated placeholder in '" + text + "'", "close it with '}'");
    out += text.substr(pos, open - pos);
    try {
      out += formatNumber(evaluateExpression(text.substr(body, close - body), vars));
    } catch (const std::invalid_argument& e) {
      throw ConfigError(where, e.what(), "placeholders use numbers, variables from `vars:` and + - * / % ( )");
    }
    pos = close + 1;
  }
  return out;
}

ConfigNodePtr substituteTree(const ConfigNodePtr& n, const std::map<std::string, double>& vars, bool dollar) {
  if (!n) return n;
  auto out = n->clone();
  std::vector<ConfigNode*> stack{out.get()};
  while (!stack.empty()) {
    ConfigNode* cur = stack.back();
    stack.pop_back();
    if (cur->isScalar()) {
      cur->setScalar(substitute(cur->scalar(), vars, dollar, cur->location()));
    } else if (cur->isSequence()) {
      for (const auto& i : cur->items()) stack.push_back(i.get());
    } else if (cur->isMap()) {
      for (const auto& e : cur->entries()) stack.push_back(e.value.get());
    }
  }
  return out;
}

std::string scalarOf(const ConfigNodePtr& n, const std::string& what, IssueList& issues) {
  if (!n || !n->isScalar()) {
    issues.add(n ? n->location() : SourceLocation{}, what + " must be a plain value" + (n ? ", got a " + n->kindName() : ""));
    return {};
  }
  return n->scalar();
}

bool validId(const std::string& id) {
  if (id.empty()) return false;
  return std::all_of(id.begin(), id.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '{' || c == '}' ||
           c == '+' || c == '*' || c == ' ';
  });
}

bool parseEndpoint(const std::string& text, Endpoint& ep) {
  const std::string t = [&] {
    auto b = text.find_first_not_of(" \t");
    auto e = text.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
  }();
  const auto dot = t.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 >= t.size()) return false;
  ep.node = t.substr(0, dot);
  std::string port = t.substr(dot + 1);
  ep.index = -1;
  if (const auto lb = port.find('['); lb != std::string::npos) {
    if (port.back() != ']') return false;
    const std::string idx = port.substr(lb + 1, port.size() - lb - 2);
    const Parsed<std::int64_t> index = parseInteger(idx);
    if (!index.value || *index.value < 0 || *index.value > 4095) return false;
    ep.index = static_cast<int>(*index.value);
    port = port.substr(0, lb);
  }
  ep.port = port;
  return !ep.port.empty();
}

struct Group {
  std::string id_template;
  int count = 1;
};

using Vars = std::map<std::string, double>;

void checkTopLevelKeys(const ConfigNodePtr& root, IssueList& issues) {
  std::set<std::string> seen_top;
  for (const auto& e : root->entries()) {
    if (!seen_top.insert(e.key).second) {
      issues.add(e.key_location, "top-level key '" + e.key + "' is given twice", "merge the two sections");
    }
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), e.key) == kTopLevelKeys.end()) {
      const std::string near = closestMatch(e.key, kTopLevelKeys);
      issues.add(e.key_location, "unknown top-level key '" + e.key + "'",
                 near.empty() ? "known keys: graph, include, plugin_paths, vars, executor, logging, nodes, connections, disconnect, processes"
                              : "did you mean '" + near + "'?");
    }
  }
}

// ---- sections -------------------------------------------------------------

// vars: evaluated in order, each may use the ones before it.
void readVars(const ConfigNodePtr& root, Vars& out, IssueList& issues) {
  auto vars = root->get("vars");
  if (!vars) return;
  if (!vars->isMap()) {
    issues.add(vars->location(), "vars must be a map of name: number");
    return;
  }
  for (const auto& e : vars->entries()) {
    try {
      const std::string text = substitute(scalarOf(e.value, "var '" + e.key + "'", issues), out, true, e.value->location());
      out[e.key] = evaluateExpression(text, out);
    } catch (const std::invalid_argument& ex) {
      issues.add(e.value->location(), "var '" + e.key + "': " + ex.what(), "vars are numbers or expressions of earlier vars");
    } catch (const ConfigError& ex) {
      for (const auto& i : ex.issues()) issues.add(i.where, i.message, i.hint);
    }
  }
}

// ${...} everywhere except vars itself.
void substituteVars(const ConfigNodePtr& root, const Vars& vars) {
  for (const auto& key : {"nodes", "connections", "executor", "logging", "plugin_paths", "processes"}) {
    if (auto n = root->get(key)) {
      auto replaced = substituteTree(n, vars, true);
      const auto loc = root->entry(key)->key_location;
      root->erase(key);
      root->set(key, replaced, loc);
    }
  }
}

// Plugin paths, relative to the file that names them.
void readPluginPaths(const ConfigNodePtr& root, const std::string& file, GraphSpec& spec, IssueList& issues) {
  auto paths = root->get("plugin_paths");
  if (!paths) return;
  if (!paths->isSequence()) {
    issues.add(paths->location(), "plugin_paths must be a list of directories");
    return;
  }
  for (const auto& p : paths->items()) {
    fs::path dir = scalarOf(p, "plugin path", issues);
    if (dir.is_relative()) dir = fs::path(p->location().file ? *p->location().file : file).parent_path() / dir;
    spec.plugin_paths.push_back(dir.lexically_normal().string());
  }
}

void readExecutor(const ConfigNodePtr& root, ExecutorSpec& executor, IssueList& issues) {
  auto ex = root->get("executor");
  if (!ex) return;
  executor.where = ex->location();
  if (ex->isScalar()) {
    executor.type = ex->scalar();
  } else if (ex->isMap()) {
    for (const auto& e : ex->entries()) {
      if (std::find(kExecutorKeys.begin(), kExecutorKeys.end(), e.key) == kExecutorKeys.end()) {
        issues.add(e.key_location, "unknown executor key '" + e.key + "'", "known: type, queue_capacity, overflow, realtime, speed");
        continue;
      }
      const std::string v = scalarOf(e.value, "executor." + e.key, issues);
      if (e.key == "type") {
        executor.type = v;
      } else if (e.key == "overflow") {
        executor.overflow = v;
      } else if (e.key == "queue_capacity") {
        const Parsed<std::int64_t> capacity = parseInteger(v);
        if (capacity.value && *capacity.value >= 1 && *capacity.value <= (1 << 20)) {
          executor.queue_capacity = static_cast<int>(*capacity.value);
        } else {
          issues.add(e.value->location(), "executor.queue_capacity: '" + v + "' is not an integer in [1, 1048576]");
        }
      } else if (e.key == "realtime") {
        const Parsed<bool> realtime = parseFlag(v);
        if (realtime.value) executor.realtime = *realtime.value;
        else issues.add(e.value->location(), "executor.realtime: " + realtime.problem, "write true or false");
      } else if (e.key == "speed") {
        const Parsed<double> speed = parseFiniteDouble(v);
        if (speed.value) executor.speed = *speed.value;
        else issues.add(e.value->location(), "executor.speed: " + speed.problem);
      }
    }
  } else {
    issues.add(ex->location(), "executor must be a name or a map");
  }
  if (executor.type != "deterministic" && executor.type != "threaded") {
    issues.add(ex->isMap() && ex->get("type") ? ex->get("type")->location() : ex->location(),
               "unknown executor type '" + executor.type + "'", "use deterministic or threaded");
  }
  if (executor.overflow != "block" && executor.overflow != "drop_oldest") {
    issues.add(ex->location(), "unknown overflow policy '" + executor.overflow + "'",
               "use block (never drops) or drop_oldest (real time only, counted and logged)");
  }
  if (executor.queue_capacity < 2) issues.add(ex->location(), "executor.queue_capacity must be at least 2");
  if (!(executor.speed > 0)) issues.add(ex->location(), "executor.speed must be positive");
}

void readLogging(const ConfigNodePtr& root, LoggingSpec& out, IssueList& issues) {
  auto lg = root->get("logging");
  if (!lg) return;
  if (lg->isScalar()) {
    out.level = lg->scalar();
  } else if (lg->isMap()) {
    if (auto l = lg->get("level")) out.level = scalarOf(l, "logging.level", issues);
    if (auto nodes = lg->get("nodes")) {
      if (!nodes->isMap()) issues.add(nodes->location(), "logging.nodes must map node id to level");
      else {
        for (const auto& e : nodes->entries()) {
          const std::string lv = scalarOf(e.value, "log level", issues);
          if (!logging::isLevelName(lv)) issues.add(e.value->location(), "unknown log level '" + lv + "'", "use trace, debug, info, warn, error, critical or off");
          out.node_levels[e.key] = lv;
        }
      }
    }
  }
  if (!logging::isLevelName(out.level)) {
    issues.add(lg->location(), "unknown log level '" + out.level + "'", "use trace, debug, info, warn, error, critical or off");
  }
}

// ---- nodes ----------------------------------------------------------------

// The keys of one `nodes:` entry other than `count:`; nothing if the entry
// is unusable (reported).
std::optional<NodeSpec> readNodeDefinition(const ConfigNode::Entry& e, IssueList& issues) {
  if (!validId(e.key)) {
    issues.add(e.key_location, "invalid node id '" + e.key + "'", "ids use letters, digits, '_' and '-' (and {i} for replicated nodes)");
    return std::nullopt;
  }
  if (!e.value->isMap()) {
    issues.add(e.value->location(), "node '" + e.key + "' must be a map with at least `plugin:`");
    return std::nullopt;
  }
  for (const auto& ne : e.value->entries()) {
    if (std::find(kNodeKeys.begin(), kNodeKeys.end(), ne.key) == kNodeKeys.end()) {
      const std::string near = closestMatch(ne.key, kNodeKeys);
      issues.add(ne.key_location, "unknown key '" + ne.key + "' in node '" + e.key + "'",
                 near.empty() ? "node keys: plugin, count, params, log_level, process, thread" : "did you mean '" + near + "'?");
    }
  }
  NodeSpec base;
  base.where = e.key_location;
  const auto* plugin = e.value->entry("plugin");
  if (!plugin) {
    issues.add(e.key_location, "node '" + e.key + "' has no `plugin:`", "name the plugin type, e.g. plugin: ukf");
    return std::nullopt;
  }
  base.plugin = scalarOf(plugin->value, "plugin", issues);
  base.plugin_where = plugin->value->location();
  base.params = e.value->get("params");
  if (auto l = e.value->get("log_level")) {
    base.log_level = scalarOf(l, "log_level", issues);
    if (!logging::isLevelName(base.log_level)) issues.add(l->location(), "unknown log level '" + base.log_level + "'");
  }
  if (auto p = e.value->get("process")) base.process = scalarOf(p, "process", issues);
  if (auto t = e.value->get("thread")) base.thread = scalarOf(t, "thread", issues);
  return base;
}

// `count:` of a node entry: -1 for a single node, 0 if wrong (reported).
int readNodeCount(const ConfigNode::Entry& e, const Vars& vars, IssueList& issues) {
  auto c = e.value->get("count");
  if (!c) {
    if (e.key.find('{') == std::string::npos) return -1;
    issues.add(e.key_location, "node '" + e.key + "' has an index placeholder but no `count:`", "add count: N");
    return 0;
  }
  const std::string text = scalarOf(c, "count", issues);
  int count = 0;
  try {
    const double v = evaluateExpression(text, vars);
    if (v < 1 || v != std::floor(v) || v > 4096) {
      issues.add(c->location(), "count of node '" + e.key + "' must be a whole number from 1 to 4096, got " + text);
      return 0;
    }
    count = static_cast<int>(v);
  } catch (const std::invalid_argument& ex) {
    issues.add(c->location(), ex.what(), "count is a number or an expression over vars");
    return 0;
  }
  if (e.key.find('{') == std::string::npos) {
    issues.add(e.key_location, "replicated node '" + e.key + "' needs an index placeholder in its id",
               "write e.g. `local_{i}` so each copy gets its own id");
    return 0;
  }
  return count;
}

// Adds the node (count < 0) or its `count` copies with {i} substituted.
void addNodeCopies(const ConfigNode::Entry& e, const NodeSpec& base, int count, GraphSpec& spec,
                   std::map<std::string, SourceLocation>& ids, IssueList& issues) {
  const int copies = count < 0 ? 1 : count;
  for (int i = 0; i < copies; ++i) {
    NodeSpec n = base;
    try {
      if (count >= 0) {
        auto vars = spec.vars;
        vars["i"] = i;
        n.id = substitute(e.key, vars, false, e.key_location);
        n.params = substituteTree(base.params, vars, false);
        n.process = substitute(base.process, vars, false, e.key_location);
        n.thread = substitute(base.thread, vars, false, e.key_location);
        n.replica = i;
        n.group = e.key;
      } else {
        n.id = e.key;
      }
    } catch (const ConfigError& ex) {
      for (const auto& is : ex.issues()) issues.add(is.where, is.message, is.hint);
      return;
    }
    if (auto it = ids.find(n.id); it != ids.end()) {
      issues.add(e.key_location, "duplicate node id '" + n.id + "'", "first defined at " + it->second.str() + "; node ids must be unique");
      continue;
    }
    ids[n.id] = e.key_location;
    spec.nodes.push_back(std::move(n));
  }
}

// Returns the replicated groups, which templated connections refer to.
std::vector<Group> readNodes(const ConfigNodePtr& root, GraphSpec& spec, IssueList& issues) {
  std::vector<Group> groups;
  auto nodes = root->get("nodes");
  if (!nodes) {
    issues.add(root->location(), "the graph has no `nodes:` section", "add `nodes:` mapping node ids to {plugin: NAME, params: {...}}");
    return groups;
  }
  if (!nodes->isMap()) {
    issues.add(nodes->location(), "`nodes:` must map node ids to node definitions", "e.g. nodes: {sim: {plugin: sim_ima}}");
    return groups;
  }
  std::map<std::string, SourceLocation> ids;
  for (const auto& e : nodes->entries()) {
    const auto base = readNodeDefinition(e, issues);
    if (!base) continue;
    const int count = readNodeCount(e, spec.vars, issues);
    if (count == 0) continue;
    if (count > 0) groups.push_back({e.key, count});
    addNodeCopies(e, *base, count, spec, ids, issues);
  }
  return groups;
}

// ---- connections ----------------------------------------------------------

// One `connections:` entry as "lhs -> rhs" text with its options.
struct ConnectionText {
  std::string text;
  ConfigNodePtr qos;
  int explicit_count = -1;
};

std::optional<ConnectionText> readConnectionText(const ConfigNodePtr& c, const Vars& vars, IssueList& issues) {
  ConnectionText out;
  if (c->isScalar()) {
    out.text = c->scalar();
    return out;
  }
  if (!c->isMap()) {
    issues.add(c->location(), "a connection is \"node.port -> node.port\" or {from:, to:, qos:}");
    return std::nullopt;
  }
  const auto from = c->get("from");
  const auto to = c->get("to");
  if (!from || !to) {
    issues.add(c->location(), "a connection map needs `from:` and `to:`");
    return std::nullopt;
  }
  out.text = scalarOf(from, "from", issues) + " -> " + scalarOf(to, "to", issues);
  out.qos = c->get("qos");
  if (auto n = c->get("count")) {
    const std::string text = scalarOf(n, "count", issues);
    try {
      const double v = evaluateExpression(text, vars);
      if (v < 1 || v != std::floor(v) || v > 4096) {
        issues.add(n->location(), "count of connection '" + out.text + "' must be a whole number from 1 to 4096, got " + text,
                   "as a node's count");
        return std::nullopt;
      }
      out.explicit_count = static_cast<int>(v);
    } catch (const std::invalid_argument& ex) {
      issues.add(n->location(), ex.what());
      return std::nullopt;
    }
  }
  for (const auto& ce : c->entries()) {
    if (ce.key != "from" && ce.key != "to" && ce.key != "qos" && ce.key != "count") {
      issues.add(ce.key_location, "unknown connection key '" + ce.key + "'", "use from, to, qos, count");
    }
  }
  return out;
}

// Copies of a templated connection: its `count:`, else the count of the
// replicated group it names; 0 if that is ambiguous (reported).
int templatedCopies(const ConfigNodePtr& c, const ConnectionText& conn, const std::string& lhs, const std::string& rhs,
                    const std::vector<Group>& groups, IssueList& issues) {
  if (conn.explicit_count > 0) return conn.explicit_count;
  std::set<int> counts;
  for (const auto& g : groups) {
    const auto matches = [&](const std::string& side) {
      const auto t = side.find_first_not_of(" \t");
      return t != std::string::npos && side.compare(t, g.id_template.size() + 1, g.id_template + ".") == 0;
    };
    if (matches(lhs) || matches(rhs)) counts.insert(g.count);
  }
  if (counts.size() != 1) {
    issues.add(c->location(),
               counts.empty() ? "connection '" + conn.text + "' uses {i} but names no replicated node"
                              : "connection '" + conn.text + "' joins replicated groups of different counts",
               "write it as {from: ..., to: ..., count: N}");
    return 0;
  }
  return *counts.begin();
}

void readConnection(const ConfigNodePtr& c, const std::vector<Group>& groups, GraphSpec& spec, IssueList& issues) {
  const auto conn = readConnectionText(c, spec.vars, issues);
  if (!conn) return;
  const std::string& text = conn->text;
  const auto arrow = text.find("->");
  if (arrow == std::string::npos) {
    issues.add(c->location(), "connection '" + text + "' has no '->'", "write \"source.port -> target.port\"");
    return;
  }
  const std::string lhs = text.substr(0, arrow);
  const std::string rhs = text.substr(arrow + 2);
  const bool templated = text.find('{') != std::string::npos;
  const int copies = templated ? templatedCopies(c, *conn, lhs, rhs, groups, issues) : 1;
  for (int i = 0; i < copies; ++i) {
    ConnectionSpec out;
    out.where = c->location();
    out.qos = conn->qos;
    std::string l = lhs, r = rhs;
    try {
      if (templated) {
        auto vars = spec.vars;
        vars["i"] = i;
        l = substitute(lhs, vars, false, c->location());
        r = substitute(rhs, vars, false, c->location());
      }
    } catch (const ConfigError& ex) {
      for (const auto& is : ex.issues()) issues.add(is.where, is.message, is.hint);
      return;
    }
    if (!parseEndpoint(l, out.from) || !parseEndpoint(r, out.to)) {
      issues.add(c->location(), "cannot read connection '" + text + "'",
                 "endpoints are node.port or node.port[index], e.g. \"sim.imu[0] -> ins.imu\"");
      return;
    }
    spec.connections.push_back(std::move(out));
  }
}

void readConnections(const ConfigNodePtr& root, const std::vector<Group>& groups, GraphSpec& spec, IssueList& issues) {
  auto conns = root->get("connections");
  if (!conns) return;
  if (!conns->isSequence()) {
    issues.add(conns->location(), "`connections:` must be a list of \"node.port -> node.port\"");
    return;
  }
  for (const auto& c : conns->items()) readConnection(c, groups, spec, issues);
}

bool sameEndpoint(const Endpoint& a, const Endpoint& b) {
  return a.node == b.node && a.port == b.port && a.index == b.index;
}

// `disconnect:` removes connections (typically of an included file, e.g. to
// route a stream through a node the including file adds); each entry, written
// as a connection, must match at least one.
void applyDisconnects(const ConfigNodePtr& root, const std::vector<Group>& groups, GraphSpec& spec, IssueList& issues) {
  auto list = root->get("disconnect");
  if (!list) return;
  if (!list->isSequence()) {
    issues.add(list->location(), "`disconnect:` must be a list of \"node.port -> node.port\"",
               "the connections to remove, written as in `connections:`");
    return;
  }
  for (const auto& c : list->items()) {
    GraphSpec removed;
    removed.vars = spec.vars;
    readConnection(c, groups, removed, issues);
    for (const ConnectionSpec& r : removed.connections) {
      const auto before = spec.connections.size();
      std::erase_if(spec.connections, [&](const ConnectionSpec& k) {
        return sameEndpoint(k.from, r.from) && sameEndpoint(k.to, r.to);
      });
      if (spec.connections.size() == before) {
        issues.add(c->location(), "disconnect '" + r.from.str() + " -> " + r.to.str() + "' matches no connection",
                   "write it exactly as the included file's connection (see graph.resolved.yaml of a run)");
      }
    }
  }
}

}  // namespace

GraphSpec loadGraphSpec(const std::string& file, const std::vector<std::string>& overrides) {
  std::vector<std::string> stack;
  ConfigNodePtr root = loadWithIncludes(file, stack);
  for (std::size_t i = 0; i < overrides.size(); ++i) applyOverride(root, overrides[i], static_cast<int>(i));

  GraphSpec spec;
  spec.file = file;
  spec.root = root;
  IssueList issues;
  checkTopLevelKeys(root, issues);
  spec.name = root->get("graph") ? scalarOf(root->get("graph"), "graph", issues) : fs::path(file).stem().string();
  readVars(root, spec.vars, issues);
  issues.throwIfAny();

  substituteVars(root, spec.vars);
  readPluginPaths(root, file, spec, issues);
  readExecutor(root, spec.executor, issues);
  readLogging(root, spec.logging, issues);
  const std::vector<Group> groups = readNodes(root, spec, issues);
  readConnections(root, groups, spec, issues);
  applyDisconnects(root, groups, spec, issues);
  issues.throwIfAny();
  return spec;
}

}  // namespace imanav
