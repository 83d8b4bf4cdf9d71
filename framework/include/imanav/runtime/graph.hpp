#pragma once
// An instantiated, validated pipeline: plugin nodes created and configured,
// connections resolved to (node, port, channel) routes, topologically sorted.
#include <memory>
#include <string>
#include <vector>

#include "imanav/runtime/graph_spec.hpp"
#include "imanav/runtime/node.hpp"
#include "imanav/runtime/plugin_registry.hpp"

namespace imanav {

struct Route {
  int node = 0;     // destination node index
  int port = 0;     // destination input port index
  int channel = 0;  // destination channel (fan-in index)
  int connection = 0;
};

struct NodeInstance {
  NodeSpec spec;
  const PluginDescriptor* plugin = nullptr;
  std::unique_ptr<Node> node;
  NodeContext context;
  int rank = 0;  // position in topological order
  struct OutputRoutes {
    std::vector<std::vector<Route>> by_channel;  // routes of `port[k]`
    std::vector<Route> every_channel;           // routes of `port` on a multi output
  };
  std::vector<OutputRoutes> outputs;  // per output port
  // input_channels[port] = number of connections into that port
  std::vector<int> input_channels;
  std::vector<bool> input_feedback;  // per input port: PortSpec::feedback
  std::vector<int> upstream;  // node indices feeding this node, feedback inputs excepted
};

struct BuildOptions {
  std::string output_dir;
  std::string log_level;  // overrides the graph's default when non-empty
};

class Graph {
 public:
  // Loads the graph's plugin paths into `registry` (if not yet loaded),
  // checks and instantiates everything; throws ConfigError with all issues.
  static std::unique_ptr<Graph> build(const GraphSpec& spec, PluginRegistry& registry,
                                      const BuildOptions& options = {});

  const GraphSpec& spec() const { return spec_; }
  std::vector<NodeInstance>& nodes() { return nodes_; }
  const std::vector<NodeInstance>& nodes() const { return nodes_; }
  const std::vector<int>& topologicalOrder() const { return order_; }
  const std::vector<ConnectionSpec>& connections() const { return spec_.connections; }
  int findNode(const std::string& id) const;

 private:
  GraphSpec spec_;
  std::vector<NodeInstance> nodes_;
  std::vector<int> order_;
};

}  // namespace imanav
