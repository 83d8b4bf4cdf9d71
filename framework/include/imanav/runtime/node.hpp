#pragma once
// The node interface: declared typed ports (in the plugin descriptor) and a
// lifecycle: configure (from validated parameters) -> start -> process* ->
// finish -> stop. Node code never knows whether its messages travel through
// an in-process queue or a DDS topic.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "imanav/filters/filter.hpp"
#include "imanav/runtime/messages.hpp"
#include "imanav/runtime/params.hpp"
#include "imanav/runtime/ports.hpp"

namespace imanav {

class PluginRegistry;

// What a node gets at configure time.
struct NodeContext {
  std::string id;            // instance id, e.g. "local_3"
  int replica = -1;          // index of a replicated node, -1 if not replicated
  std::string graph_name;
  std::string output_dir;    // empty when the run writes no files
  std::string graph_dir;     // directory of the graph file (for relative paths)
  ParamSet params;
  std::shared_ptr<spdlog::logger> log;
  const PluginRegistry* registry = nullptr;
  const PortList* ports = nullptr;
  const std::vector<int>* input_channels = nullptr;  // connected channels per input port (during configure)
  SourceLocation location;   // of the node in the graph file

  // A path parameter made absolute: relative paths are taken from the graph
  // file's directory; "builtin:NAME" names a file shipped in configs/
  // (e.g. "builtin:motion/paper-flight.yaml"). Throws ConfigError located at
  // the parameter if the file does not exist.
  std::string resolvePath(const std::string& param) const;

  int inputPort(const std::string& name) const;   // throws if unknown
  int outputPort(const std::string& name) const;  // throws if unknown
  // How many channels are connected to an input port (0: left unconnected),
  // so that a node can require an optional input its parameters need.
  int inputConnections(const std::string& name) const;

  // Builds a filter plugin instance by name, validating `params` (a YAML
  // map, may be null) against that plugin's schema.
  std::unique_ptr<filters::Filter> createFilter(const std::string& plugin,
                                                const ConfigNodePtr& params,
                                                const SourceLocation& where) const;
};

// A message handed to a node: which input port and channel it came in on.
struct Input {
  int port = 0;
  int channel = 0;
  const Message& message;

  template <class T>
  const T& as() const { return std::get<T>(message); }
  Timestamp time() const { return header(message).t; }
};

// Where a node puts its results. Implemented by the executors.
class Output {
 public:
  virtual ~Output() = default;
  virtual void emit(int port, const Message& message, int channel = 0) = 0;
  // Simulation time the executor is at (the input being processed).
  virtual Timestamp now() const = 0;
};

class SourceNode;

class Node {
 public:
  virtual ~Node() = default;
  virtual void configure(NodeContext& context) = 0;
  virtual void start() {}
  virtual void process(const Input& in, Output& out) {}
  // All inputs have ended: flush buffered work, write files. Emitting is
  // not possible any more (downstream nodes have been told the stream ended).
  virtual void finish() {}
  virtual void stop() {}
  // An input channel ended early: its producer, in another process, was lost
  // (docs/distributed.md). Called in order, after that channel's last
  // message; the node carries on without it (degraded) and may not emit
  // here. inputResumed: the producer came back; its messages follow.
  virtual void inputEnded(int port, int channel) {}
  virtual void inputResumed(int port, int channel) {}
  // For an output port that answers an input (PortSpec::answers): whether
  // the node may still emit on it before it takes another message of that
  // input (an answer is owed, e.g. a GNSS fix held for the next epoch). True,
  // the safe answer, by default; the threaded executor checks a false one
  // (an emission on the port then throws a RuntimeFault).
  virtual bool owesAnswer(int output_port) const { return true; }
  // Number of channels of a multi output port once configured, or -1 if
  // any index is acceptable.
  virtual int outputChannels(int port) const { return -1; }
  virtual SourceNode* asSource() { return nullptr; }
};

// A node that produces data: the executor asks for the time of its next
// message and then lets it emit everything stamped with that time.
class SourceNode : public Node {
 public:
  // Timestamp of the next emission, or nullopt at end of data.
  virtual std::optional<Timestamp> nextTime() = 0;
  // Emits the messages of the next epoch; each stamped >= nextTime().
  virtual void emitNext(Output& out) = 0;
  // Whether nextTime() may wait for data from outside (a subscription, a
  // device): the threaded executor then hands each epoch to its consumers at
  // once. A replay source (a file, a simulation) answers false, and its
  // epochs are handed over in batches.
  virtual bool live() const { return true; }
  SourceNode* asSource() final { return this; }
};

}  // namespace imanav
