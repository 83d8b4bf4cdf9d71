#include "imanav/runtime/graph.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <queue>
#include <set>
#include <tuple>

#include "imanav/runtime/logging.hpp"

namespace imanav {

namespace {

std::vector<std::string> portNames(const PortList& ports, PortDirection dir) {
  std::vector<std::string> out;
  for (const auto& p : ports) {
    if (p.direction == dir) out.push_back(p.name);
  }
  return out;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

// Index of a port among the ports of one direction, or -1.
int portIndex(const PortList& ports, const std::string& name, PortDirection dir, const PortSpec** spec) {
  int index = 0;
  for (const auto& p : ports) {
    if (p.direction != dir) continue;
    if (p.name == name) {
      *spec = &p;
      return index;
    }
    ++index;
  }
  return -1;
}

// ---- passes of Graph::build -------------------------------------------------

void loadPluginPaths(const GraphSpec& spec, PluginRegistry& registry, IssueList& issues) {
  for (const auto& dir : spec.plugin_paths) {
    std::vector<std::string> errors;
    registry.loadDirectory(dir, errors);
    for (const auto& e : errors) {
      SourceLocation where = spec.root->entry("plugin_paths") ? spec.root->entry("plugin_paths")->key_location
                                                               : spec.root->location();
      issues.add(where, e, "fix or remove the library, or the plugin path");
    }
  }
}

// A node instance per node spec: its plugin looked up, its parameters
// validated, its port bookkeeping sized. Nothing is created yet.
std::vector<NodeInstance> resolvePlugins(const GraphSpec& spec, const PluginRegistry& registry, IssueList& issues) {
  std::vector<NodeInstance> nodes;
  for (const auto& ns : spec.nodes) {
    const PluginDescriptor* d = registry.find(ns.plugin);
    if (!d) {
      const std::string near = closestMatch(ns.plugin, registry.names());
      issues.add(ns.plugin_where, "unknown plugin '" + ns.plugin + "' for node '" + ns.id + "'",
                 (near.empty() ? "" : "did you mean '" + near + "'? ") + "`imanav plugins` lists the " +
                     std::to_string(registry.names().size()) + " loaded plugins");
      continue;
    }
    if (d->kind == PluginKind::Filter || d->kind == PluginKind::Tool) {
      issues.add(ns.plugin_where,
                 "plugin '" + ns.plugin + "' is a " + std::string(pluginKindName(d->kind)) + ", not a graph node",
                 d->kind == PluginKind::Filter ? "filters are chosen by a node parameter, e.g. `filter: " + ns.plugin + "`"
                                               : "tools run from the command line");
      continue;
    }
    NodeInstance inst;
    inst.spec = ns;
    inst.plugin = d;
    inst.context.params = validateParams(d->params, ns.params, ns.where, "node '" + ns.id + "' (" + ns.plugin + ")", issues);
    nodes.push_back(std::move(inst));
  }
  for (auto& n : nodes) {
    n.outputs.resize(portNames(n.plugin->ports, PortDirection::Output).size());
    n.input_channels.assign(portNames(n.plugin->ports, PortDirection::Input).size(), 0);
    for (const auto& p : n.plugin->ports)
      if (p.direction == PortDirection::Input) n.input_feedback.push_back(p.feedback);
  }
  return nodes;
}

// Resolves the connections to routes between the nodes' ports.
class Wiring {
 public:
  Wiring(std::vector<NodeInstance>& nodes, IssueList& issues) : nodes_(nodes), issues_(issues) {
    for (std::size_t i = 0; i < nodes_.size(); ++i) index_of_[nodes_[i].spec.id] = static_cast<int>(i);
    for (const auto& n : nodes_) all_ids_.push_back(n.spec.id);
  }

  // Connection number `ci` of the graph; problems go to the issues.
  void connect(const ConnectionSpec& c, int ci) {
    Resolved r{};
    if (!resolveEndpoint(c, c.from, PortDirection::Output, r.from_node, r.from_port, &r.from_spec)) return;
    if (!resolveEndpoint(c, c.to, PortDirection::Input, r.to_node, r.to_port, &r.to_spec)) return;
    if (!compatible(c, r)) return;
    addRoute(c, ci, r);
  }

 private:
  struct Resolved {
    int from_node, from_port, to_node, to_port;
    const PortSpec* from_spec;
    const PortSpec* to_spec;
  };

  bool resolveEndpoint(const ConnectionSpec& c, const Endpoint& ep, PortDirection dir, int& node, int& port,
                       const PortSpec** ps) {
    auto it = index_of_.find(ep.node);
    if (it == index_of_.end()) {
      const std::string near = closestMatch(ep.node, all_ids_);
      issues_.add(c.where, "connection names unknown node '" + ep.node + "'",
                  (near.empty() ? "" : "did you mean '" + near + "'? ") + "nodes: " + joinNames(all_ids_));
      return false;
    }
    node = it->second;
    const auto& ports = nodes_[node].plugin->ports;
    port = portIndex(ports, ep.port, dir, ps);
    if (port >= 0) return true;
    const PortSpec* other = nullptr;
    const bool wrong_way = portIndex(ports, ep.port, dir == PortDirection::Input ? PortDirection::Output : PortDirection::Input, &other) >= 0;
    const auto names = portNames(ports, dir);
    const std::string near = closestMatch(ep.port, names);
    issues_.add(c.where,
                wrong_way ? "port '" + ep.str() + "' is an " + std::string(dir == PortDirection::Input ? "output" : "input") +
                                ", it cannot be the " + (dir == PortDirection::Input ? "target" : "source") + " of a connection"
                          : "unknown " + std::string(dir == PortDirection::Input ? "input" : "output") + " port '" + ep.port +
                                "' on node '" + ep.node + "' (" + nodes_[node].plugin->name + ")",
                (near.empty() ? "" : "did you mean '" + near + "'? ") + std::string(dir == PortDirection::Input ? "inputs: " : "outputs: ") +
                    joinNames(names));
    return false;
  }

  // Message types, channel indices and self-loops.
  bool compatible(const ConnectionSpec& c, const Resolved& r) {
    if (r.from_spec->type != r.to_spec->type) {
      issues_.add(c.where,
                  "port type mismatch: " + c.from.str() + " carries " + std::string(messageTypeName(r.from_spec->type)) +
                      " messages but " + c.to.str() + " expects " + std::string(messageTypeName(r.to_spec->type)),
                  "connect ports of the same message type");
      return false;
    }
    if (c.from.index >= 0 && !r.from_spec->multi) {
      issues_.add(c.where, "output '" + c.from.node + "." + c.from.port + "' is not an array port; drop the [index]");
      return false;
    }
    if (c.to.index >= 0 && !r.to_spec->multi) {
      issues_.add(c.where, "input '" + c.to.node + "." + c.to.port + "' is not a fan-in port; drop the [index]");
      return false;
    }
    if (r.from_node == r.to_node) {
      issues_.add(c.where, "connection '" + c.from.str() + " -> " + c.to.str() + "' feeds a node into itself",
                  "the graph must be acyclic");
      return false;
    }
    return true;
  }

  // Takes an input channel of the target and routes the source's output to it.
  void addRoute(const ConnectionSpec& c, int ci, const Resolved& r) {
    auto& from = nodes_[r.from_node];
    auto& to = nodes_[r.to_node];
    int channel = c.to.index >= 0 ? c.to.index : to.input_channels[r.to_port];
    if (!r.to_spec->multi && to.input_channels[r.to_port] > 0) {
      issues_.add(c.where, "input '" + c.to.str() + "' is already connected", "it takes exactly one connection; use a fan-in port for more");
      return;
    }
    if (!used_channels_.insert({r.to_node, r.to_port, channel}).second) {
      issues_.add(c.where, "channel " + std::to_string(channel) + " of input '" + c.to.node + "." + c.to.port + "' is connected twice",
                  "give each connection into a fan-in port its own index, or none");
      return;
    }
    to.input_channels[r.to_port] = std::max(to.input_channels[r.to_port], channel + 1);
    Route route{r.to_node, r.to_port, channel, ci};
    auto& out = from.outputs[r.from_port];
    if (r.from_spec->multi && c.from.index < 0) {
      out.every_channel.push_back(route);
    } else {
      const int k = std::max(0, c.from.index);
      if (static_cast<int>(out.by_channel.size()) <= k) out.by_channel.resize(k + 1);
      out.by_channel[k].push_back(route);
    }
    if (!r.to_spec->feedback && std::find(to.upstream.begin(), to.upstream.end(), r.from_node) == to.upstream.end())
      to.upstream.push_back(r.from_node);
  }

  std::vector<NodeInstance>& nodes_;
  IssueList& issues_;
  std::map<std::string, int> index_of_;
  std::vector<std::string> all_ids_;
  std::set<std::tuple<int, int, int>> used_channels_;
};

void checkRequiredInputs(const std::vector<NodeInstance>& nodes, IssueList& issues) {
  for (const auto& n : nodes) {
    int index = 0;
    for (const auto& p : n.plugin->ports) {
      if (p.direction != PortDirection::Input) continue;
      if (p.required && n.input_channels[index] == 0) {
        issues.add(n.spec.where, "required input '" + n.spec.id + "." + p.name + "' (" + std::string(messageTypeName(p.type)) + ") is not connected",
                   "add a connection \"<node>.<port> -> " + n.spec.id + "." + p.name + "\"" + (p.doc.empty() ? "" : " (" + p.doc + ")"));
      }
      ++index;
    }
  }
}

// Reports the cycle through the nodes Kahn's algorithm left over (indegree > 0),
// found by walking back along upstream edges.
void reportCycle(const GraphSpec& spec, const std::vector<NodeInstance>& nodes, const std::vector<int>& indegree,
                 IssueList& issues) {
  const int count = static_cast<int>(nodes.size());
  int start = -1;
  for (int i = 0; i < count; ++i) {
    if (indegree[i] > 0) start = i;
  }
  std::vector<int> path{start};
  std::set<int> on_path{start};
  int cur = start;
  for (;;) {
    int next = -1;
    for (int u : nodes[cur].upstream) {
      if (indegree[u] > 0) {
        next = u;
        break;
      }
    }
    if (next < 0 || on_path.count(next)) {
      if (next >= 0) path.push_back(next);
      break;
    }
    path.push_back(next);
    on_path.insert(next);
    cur = next;
  }
  std::string text;
  for (auto it = path.rbegin(); it != path.rend(); ++it) text += (text.empty() ? "" : " -> ") + nodes[*it].spec.id;
  SourceLocation where = nodes[start].spec.where;
  for (const auto& c : spec.connections) {
    if (c.to.node == nodes[path[0]].spec.id && c.from.node == nodes[path[1]].spec.id) where = c.where;
  }
  issues.add(where, "the graph has a cycle: " + text,
             "connections must form a directed acyclic graph; a loop may only close through a feedback input "
             "(docs/architecture.md)");
}

// Topological order (Kahn, ties in file order); a remainder means a cycle.
std::vector<int> sortTopologically(const GraphSpec& spec, const std::vector<NodeInstance>& nodes, IssueList& issues) {
  const int count = static_cast<int>(nodes.size());
  std::vector<int> order;
  std::vector<int> indegree(count, 0);
  for (int i = 0; i < count; ++i) indegree[i] = static_cast<int>(nodes[i].upstream.size());
  std::vector<std::vector<int>> downstream(count);
  for (int i = 0; i < count; ++i) {
    for (int u : nodes[i].upstream) downstream[u].push_back(i);
  }
  std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
  for (int i = 0; i < count; ++i) {
    if (indegree[i] == 0) ready.push(i);
  }
  while (!ready.empty()) {
    const int i = ready.top();
    ready.pop();
    order.push_back(i);
    for (int d : downstream[i]) {
      if (--indegree[d] == 0) ready.push(d);
    }
  }
  if (static_cast<int>(order.size()) != count) reportCycle(spec, nodes, indegree, issues);
  return order;
}

// Explicit channel indices `port[k]` beyond what the configured node emits.
void checkOutputChannels(const GraphSpec& spec, const NodeInstance& n, IssueList& issues) {
  for (std::size_t p = 0; p < n.outputs.size(); ++p) {
    const int channels = n.node->outputChannels(static_cast<int>(p));
    if (channels < 0) continue;
    for (std::size_t k = 0; k < n.outputs[p].by_channel.size(); ++k) {
      if (!n.outputs[p].by_channel[k].empty() && static_cast<int>(k) >= channels) {
        const auto& route = n.outputs[p].by_channel[k].front();
        issues.add(spec.connections[route.connection].where,
                   "channel index " + std::to_string(k) + " is out of range for output '" + n.spec.id + "." +
                       portNames(n.plugin->ports, PortDirection::Output)[p] + "' which has " + std::to_string(channels) + " channels",
                   "use an index from 0 to " + std::to_string(channels - 1));
      }
    }
  }
}

// Creates and configures every node (nothing is started here).
void configureNodes(const GraphSpec& spec, PluginRegistry& registry, const BuildOptions& options,
                    std::vector<NodeInstance>& nodes, IssueList& issues) {
  for (auto& n : nodes) {
    n.context.id = n.spec.id;
    n.context.replica = n.spec.replica;
    n.context.graph_name = spec.name;
    n.context.output_dir = options.output_dir;
    n.context.graph_dir = std::filesystem::absolute(spec.file).parent_path().string();
    n.context.registry = &registry;
    n.context.ports = &n.plugin->ports;
    n.context.input_channels = &n.input_channels;
    n.context.location = n.spec.where;
    std::string level = n.spec.log_level;
    if (auto it = spec.logging.node_levels.find(n.spec.id); it != spec.logging.node_levels.end()) level = it->second;
    if (level.empty()) level = options.log_level.empty() ? spec.logging.level : options.log_level;
    n.context.log = logging::get(n.spec.id, level);
    try {
      n.node = n.plugin->create_node();
      n.node->configure(n.context);
    } catch (const ConfigError& e) {
      for (const auto& i : e.issues()) issues.add(i.where, i.message, i.hint);
      continue;
    } catch (const std::exception& e) {
      issues.add(n.spec.where, "node '" + n.spec.id + "' (" + n.plugin->name + ") rejected its configuration: " + e.what());
      continue;
    }
    checkOutputChannels(spec, n, issues);
  }
}

}  // namespace

int Graph::findNode(const std::string& id) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].spec.id == id) return static_cast<int>(i);
  }
  return -1;
}

std::unique_ptr<Graph> Graph::build(const GraphSpec& spec, PluginRegistry& registry, const BuildOptions& options) {
  auto graph = std::unique_ptr<Graph>(new Graph());
  graph->spec_ = spec;
  IssueList issues;
  loadPluginPaths(spec, registry, issues);
  graph->nodes_ = resolvePlugins(spec, registry, issues);
  issues.throwIfAny();

  Wiring wiring(graph->nodes_, issues);
  for (std::size_t ci = 0; ci < spec.connections.size(); ++ci) wiring.connect(spec.connections[ci], static_cast<int>(ci));
  checkRequiredInputs(graph->nodes_, issues);
  graph->order_ = sortTopologically(spec, graph->nodes_, issues);
  issues.throwIfAny();
  for (std::size_t r = 0; r < graph->order_.size(); ++r) graph->nodes_[graph->order_[r]].rank = static_cast<int>(r);

  configureNodes(spec, registry, options, graph->nodes_, issues);
  issues.throwIfAny();
  return graph;
}

}  // namespace imanav
