#pragma once
// A pipeline as read from YAML: includes merged, command-line overrides
// applied, variables and replicated nodes expanded. Nothing is instantiated.
#include <map>
#include <string>
#include <vector>

#include "imanav/base/config_node.hpp"

namespace imanav {

struct NodeSpec {
  std::string id;
  std::string plugin;
  int replica = -1;           // index within a replicated group, -1 if single
  std::string group;          // id template of a replicated group ("local_{i}")
  ConfigNodePtr params;       // map or null; placeholders substituted
  std::string log_level;      // empty = graph default
  std::string process;        // deployment: process name, empty = "main"
  // Threaded executor: nodes of a process with the same thread name run on
  // one thread; empty = the process's "main" thread (a source: its own).
  std::string thread;
  SourceLocation where;       // of the node's id key
  SourceLocation plugin_where;
};

struct Endpoint {
  std::string node;
  std::string port;
  int index = -1;  // explicit channel index `port[k]`, -1 when absent
  std::string str() const;
};

struct ConnectionSpec {
  Endpoint from;
  Endpoint to;
  SourceLocation where;
  ConfigNodePtr qos;  // transport options (DDS), may be null
};

struct ExecutorSpec {
  std::string type = "deterministic";  // deterministic | threaded
  int queue_capacity = 1024;           // per connection, threaded executor
  std::string overflow = "block";      // block | drop_oldest (real time only)
  bool realtime = false;               // pace sources by wall clock
  double speed = 1.0;                  // real-time factor when pacing
  SourceLocation where;
};

struct LoggingSpec {
  std::string level = "info";
  std::map<std::string, std::string> node_levels;
};

struct GraphSpec {
  std::string name;
  std::string file;                        // top-level graph file
  std::vector<std::string> plugin_paths;   // absolute
  std::map<std::string, double> vars;
  std::vector<NodeSpec> nodes;
  std::vector<ConnectionSpec> connections;
  ExecutorSpec executor;
  LoggingSpec logging;
  ConfigNodePtr root;                      // merged document (after overrides)
};

// Reads a graph file. `overrides` are "dotted.path=value" strings applied
// after includes (e.g. "nodes.ima.params.imu_count=8", "vars.imus=32").
// Throws ConfigError listing every problem with file:line:column.
GraphSpec loadGraphSpec(const std::string& file, const std::vector<std::string>& overrides = {});

// Evaluates an integer/real expression over variables: + - * / % ( ) and
// names. Throws std::invalid_argument with a message on a bad expression.
double evaluateExpression(const std::string& expr, const std::map<std::string, double>& vars);

}  // namespace imanav
