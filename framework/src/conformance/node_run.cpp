#include "node_run.hpp"

#include <cstdio>

#include "imanav/base/config_error.hpp"
#include "imanav/runtime/logging.hpp"

namespace imanav::conformance::detail {

namespace {

class RecordingOutput final : public Output {
 public:
  explicit RecordingOutput(RunRecord& r) : record_(r) {}
  void emit(int port, const Message& m, int channel) override {
    record_.emissions.push_back({port, channel, m, now_, finished_, in_feedback_});
  }
  Timestamp now() const override { return now_; }
  void at(Timestamp t, bool feedback = false) {
    now_ = t;
    in_feedback_ = feedback;
  }
  void finished() { finished_ = true; }

 private:
  RunRecord& record_;
  Timestamp now_ = 0;
  bool finished_ = false;
  bool in_feedback_ = false;
};

// Whether input port `port` (index among the inputs) is a feedback input.
bool isFeedbackInput(const PluginDescriptor& d, int port) {
  int index = 0;
  for (const auto& p : d.ports) {
    if (p.direction != PortDirection::Input) continue;
    if (index++ == port) return p.feedback;
  }
  return false;
}

std::string seconds(Timestamp t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g s", toSeconds(t));
  return buf;
}

std::string describe(const std::exception& e) {
  if (const auto* c = dynamic_cast<const ConfigError*>(&e)) {
    std::string out;
    for (const auto& i : c->issues()) out += (out.empty() ? "" : "; ") + i.message;
    return out;
  }
  return e.what();
}

// Runs `body`; an exception becomes the record's failure, tagged by stage.
template <class Body>
bool stage(RunRecord& r, const char* name, Body&& body) {
  try {
    body();
    return true;
  } catch (const std::exception& e) {
    r.failure = std::string(name) + ": " + describe(e);
  } catch (...) {
    r.failure = std::string(name) + ": unknown exception";
  }
  return false;
}

int outputCount(const PluginDescriptor& d) {
  int n = 0;
  for (const auto& p : d.ports) n += p.direction == PortDirection::Output;
  return n;
}

struct Instance {
  std::unique_ptr<Node> node;
  NodeContext context;
};

bool configure(const RunSetup& s, const std::string& output_dir, Instance& inst, RunRecord& r) {
  inst.context.id = s.plugin->name;
  inst.context.graph_name = "conformance";
  inst.context.output_dir = output_dir;
  inst.context.graph_dir = s.graph_dir;
  inst.context.params = s.params;
  inst.context.log = logging::get("conformance." + s.plugin->name, "warn");
  inst.context.registry = s.registry;
  inst.context.ports = &s.plugin->ports;
  inst.context.location = s.where;
  if (!stage(r, "create_node", [&] {
        inst.node = s.plugin->create_node();
        if (!inst.node) throw std::runtime_error("create_node returned null");
      })) {
    return false;
  }
  if (!stage(r, "configure", [&] { inst.node->configure(inst.context); })) return false;
  for (int p = 0; p < outputCount(*s.plugin); ++p) r.channels.push_back(inst.node->outputChannels(p));
  return stage(r, "start", [&] { inst.node->start(); });
}

void finishAndStop(Instance& inst, RecordingOutput& out, RunRecord& r, bool ran) {
  out.finished();
  if (ran) stage(r, "finish", [&] { inst.node->finish(); });
  const std::string failure = r.failure;
  if (!stage(r, "stop", [&] { inst.node->stop(); }) && !failure.empty()) r.failure = failure + "; " + r.failure;
}

}  // namespace

RunRecord runSource(const RunSetup& s, const SourceLimits& limits, ScratchDir& dir) {
  RunRecord r;
  Instance inst;
  if (!configure(s, dir.path(), inst, r)) {
    dir.takeFiles();
    return r;
  }
  SourceNode* src = inst.node->asSource();
  RecordingOutput out(r);
  if (!src) {
    r.failure = "configure: a source plugin's node is not a SourceNode";
    finishAndStop(inst, out, r, false);
    r.files = dir.takeFiles();
    return r;
  }
  const bool ran = stage(r, "run", [&] {
    std::optional<Timestamp> first, last;
    for (;;) {
      const std::optional<Timestamp> t = src->nextTime();
      if (!t) {
        r.ended = true;
        for (int k = 0; k < 3; ++k) {
          if (const auto again = src->nextTime()) {
            r.stream_problems.push_back("nextTime() returned " + seconds(*again) + " after reporting end of data");
            break;
          }
        }
        break;
      }
      if (last && *t < *last) {
        r.stream_problems.push_back("nextTime() went back from " + seconds(*last) + " to " + seconds(*t));
      }
      if (!first) first = t;
      if (r.epochs >= limits.max_epochs || *t - *first > limits.max_span) break;
      last = t;
      out.at(*t);
      src->emitNext(out);
      ++r.epochs;
    }
  });
  finishAndStop(inst, out, r, ran);
  r.files = dir.takeFiles();
  return r;
}

RunRecord runNode(const RunSetup& s, const std::vector<SyntheticInput>& inputs, ScratchDir& dir) {
  RunRecord r;
  Instance inst;
  if (!configure(s, dir.path(), inst, r)) {
    dir.takeFiles();
    return r;
  }
  RecordingOutput out(r);
  const bool ran = stage(r, "process", [&] {
    for (const auto& in : inputs) {
      out.at(header(in.message).t, isFeedbackInput(*s.plugin, in.port));
      inst.node->process(Input{in.port, in.channel, in.message}, out);
      ++r.epochs;
    }
  });
  if (!ran) r.failure += " (input #" + std::to_string(r.epochs) + ")";
  finishAndStop(inst, out, r, ran);
  r.files = dir.takeFiles();
  return r;
}

}  // namespace imanav::conformance::detail
