#pragma once
// Runs one node instance the way an executor would, recording everything it
// emits: sources by pulling nextTime()/emitNext(), other nodes by feeding
// them inputs in timestamp order.
#include <map>
#include <string>
#include <vector>

#include "imanav/runtime/plugin_registry.hpp"
#include "scratch_dir.hpp"
#include "synthetic_inputs.hpp"

namespace imanav::conformance::detail {

struct Emission {
  int port = 0;
  int channel = 0;
  Message message;
  Timestamp now = 0;          // executor time when it was emitted
  bool after_finish = false;  // emitted from finish() or stop()
  bool in_feedback = false;   // emitted while handling a feedback input (PortSpec::feedback)
};

struct RunRecord {
  std::string failure;  // "<stage>: <what>" when the run could not complete
  std::vector<Emission> emissions;
  std::vector<int> channels;  // outputChannels() per output port after configure
  long epochs = 0;            // source epochs run, or inputs delivered
  bool ended = false;         // a source reported end of data
  std::vector<std::string> stream_problems;  // nextTime() going back or reviving
  std::map<std::string, std::string> files;  // written under output_dir: relative path -> bytes
};

struct RunSetup {
  const PluginDescriptor* plugin = nullptr;
  ParamSet params;
  const PluginRegistry* registry = nullptr;
  std::string graph_dir;
  SourceLocation where;
};

struct SourceLimits {
  long max_epochs = 2000;
  Timestamp max_span = 30 * kNanosPerSecond;
};

// `dir` is the node's output_dir; its files end up in RunRecord::files.
RunRecord runSource(const RunSetup& setup, const SourceLimits& limits, ScratchDir& dir);
RunRecord runNode(const RunSetup& setup, const std::vector<SyntheticInput>& inputs, ScratchDir& dir);

}  // namespace imanav::conformance::detail
