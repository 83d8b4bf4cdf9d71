#include "node_checks.hpp"

#include <algorithm>
#include <map>

#include "imanav/conformance/message_equal.hpp"

namespace imanav::conformance::detail {

namespace {

std::vector<const PortSpec*> outputs(const PluginDescriptor& d) {
  std::vector<const PortSpec*> out;
  for (const auto& p : d.ports) {
    if (p.direction == PortDirection::Output) out.push_back(&p);
  }
  return out;
}

// Appends a problem once; the detail stays one readable line.
void note(std::string& list, const std::string& what) {
  if (list.size() < 300 && list.find(what) == std::string::npos) list += (list.empty() ? "" : "; ") + what;
}

std::string seconds(Timestamp t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g s", toSeconds(t));
  return buf;
}

CheckLine make(const PluginDescriptor& d, const char* check, long bad, const std::string& measure,
               std::string detail) {
  CheckLine l;
  l.plugin = d.name;
  l.check = check;
  l.pass = bad == 0;
  l.measured = static_cast<double>(bad);
  l.measure = measure;
  l.bound = "= 0";
  l.detail = std::move(detail);
  return l;
}

bool lateStage(const std::string& failure) { return failure.rfind("finish:", 0) == 0 || failure.rfind("stop:", 0) == 0; }

CheckLine portsMatch(const PluginDescriptor& d, const RunRecord& r, bool is_source) {
  const auto outs = outputs(d);
  long bad = 0;
  std::string problems;
  std::map<int, long> per_port;
  for (const auto& e : r.emissions) {
    if (e.port < 0 || e.port >= static_cast<int>(outs.size())) {
      ++bad;
      note(problems, "emitted on output #" + std::to_string(e.port) + " of " + std::to_string(outs.size()));
      continue;
    }
    const PortSpec& p = *outs[e.port];
    ++per_port[e.port];
    if (e.in_feedback) {
      ++bad;
      note(problems, "emitted on '" + p.name + "' while handling a feedback input (executors refuse this)");
      continue;
    }
    if (messageType(e.message) != p.type) {
      ++bad;
      note(problems, "a " + std::string(messageTypeName(messageType(e.message))) + " on port '" + p.name +
                         "' declared " + std::string(messageTypeName(p.type)));
      continue;
    }
    const int channels = r.channels[e.port];
    const bool channel_ok = p.multi ? e.channel >= 0 && (channels < 0 || e.channel < channels) : e.channel == 0;
    if (!channel_ok) {
      ++bad;
      note(problems, "channel " + std::to_string(e.channel) + " on port '" + p.name + "' (" +
                         (p.multi ? std::to_string(channels) + " channels" : std::string("not a multi port")) + ")");
    }
  }
  std::string counts;
  for (std::size_t p = 0; p < outs.size(); ++p) {
    counts += (counts.empty() ? "" : ", ") + outs[p]->name + ": " + std::to_string(per_port[static_cast<int>(p)]);
  }
  if (is_source && r.emissions.empty()) {
    ++bad;
    note(problems, "the source emitted nothing");
  }
  return make(d, "ports_match_emissions", bad, "bad_emissions",
              problems.empty() ? std::to_string(r.emissions.size()) + " emissions (" + (outs.empty() ? "no output ports" : counts) + ")"
                               : problems);
}

CheckLine timestamps(const PluginDescriptor& d, const RunRecord& r, bool is_source) {
  long bad = 0;
  std::string problems;
  std::map<int, Timestamp> last;
  for (const auto& e : r.emissions) {
    if (e.after_finish) continue;  // reported by end_of_stream
    const Timestamp t = header(e.message).t;
    if (t < e.now) {
      ++bad;
      note(problems, "stamped " + seconds(t) + " while at " + seconds(e.now) +
                         (is_source ? " (before nextTime())" : " (before the input being processed)"));
    }
    if (auto it = last.find(e.port); it != last.end() && t < it->second) {
      ++bad;
      note(problems, "output #" + std::to_string(e.port) + " went back from " + seconds(it->second) + " to " +
                         seconds(t));
    }
    last[e.port] = std::max(last[e.port], t);
  }
  for (const auto& p : r.stream_problems) {
    if (p.find("went back") != std::string::npos) ++bad, note(problems, p);
  }
  return make(d, "timestamps_non_decreasing", bad, "violations",
              problems.empty() ? "per port, and never before the time being processed" : problems);
}

CheckLine endOfStream(const PluginDescriptor& d, const RunRecord& r, bool is_source) {
  long bad = 0;
  std::string problems;
  for (const auto& p : r.stream_problems) {
    if (p.find("after reporting end") != std::string::npos) ++bad, note(problems, p);
  }
  const auto late = std::count_if(r.emissions.begin(), r.emissions.end(), [](const Emission& e) { return e.after_finish; });
  if (late) ++bad, note(problems, std::to_string(late) + " emissions from finish()/stop(), after the end of stream");
  if (lateStage(r.failure)) ++bad, note(problems, r.failure);
  std::string how;
  if (is_source) {
    how = r.ended ? "end of data after " + std::to_string(r.epochs) + " epochs"
                  : "cap reached after " + std::to_string(r.epochs) + " epochs (no end of data seen)";
  } else {
    how = std::to_string(r.epochs) + " inputs";
  }
  return make(d, "end_of_stream", bad, "problems", problems.empty() ? how + "; finish() and stop() clean" : problems);
}

CheckLine deterministic(const PluginDescriptor& d, const RunRecord& a, const RunRecord& b) {
  long differ = 0;
  std::string problems;
  const std::size_t n = std::min(a.emissions.size(), b.emissions.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Emission& x = a.emissions[i];
    const Emission& y = b.emissions[i];
    if (x.port != y.port || x.channel != y.channel || !sameMessage(x.message, y.message)) {
      if (differ == 0) note(problems, "first difference at emission #" + std::to_string(i));
      ++differ;
    }
  }
  if (a.emissions.size() != b.emissions.size()) {
    differ += static_cast<long>(std::max(a.emissions.size(), b.emissions.size()) - n);
    note(problems, std::to_string(a.emissions.size()) + " vs " + std::to_string(b.emissions.size()) + " emissions");
  }
  if (a.epochs != b.epochs || a.ended != b.ended) ++differ, note(problems, "runs of different length");
  if (a.files != b.files) ++differ, note(problems, "the files written differ");
  return make(d, "deterministic", differ, "differing",
              problems.empty() ? "two instances: " + std::to_string(a.emissions.size()) + " emissions and " +
                                     std::to_string(a.files.size()) + " files bit-identical"
                               : problems);
}

}  // namespace

std::vector<CheckLine> runChecks(const PluginDescriptor& d, const RunRecord& a, const RunRecord& b, bool is_source) {
  CheckLine runs = make(d, "configures_and_runs", 0, "", "");
  const bool early_failure = !a.failure.empty() && !lateStage(a.failure);
  runs.pass = !early_failure;
  const bool configure_failed = a.failure.rfind("configure:", 0) == 0;
  runs.detail = early_failure ? a.failure + (configure_failed ? " (if it needs parameters, give them with --params FILE)" : "")
                              : std::to_string(a.epochs) + (is_source ? " epochs, " : " inputs, ") +
                                    std::to_string(a.emissions.size()) + " emissions";
  const bool never_ran = early_failure && a.failure.rfind("run:", 0) != 0 && a.failure.rfind("process:", 0) != 0;
  if (never_ran) return {runs};
  return {runs, portsMatch(d, a, is_source), timestamps(d, a, is_source), endOfStream(d, a, is_source),
          deterministic(d, a, b)};
}

std::vector<CheckLine> sourceChecks(const RunSetup& s, const ConformanceOptions& o) {
  SourceLimits limits;
  limits.max_epochs = o.quick ? std::min(o.max_epochs, 500) : o.max_epochs;
  limits.max_span = fromSeconds(o.quick ? std::min(o.max_seconds, 5.0) : o.max_seconds);
  ScratchDir dir;
  const RunRecord a = runSource(s, limits, dir);
  const RunRecord b = runSource(s, limits, dir);
  return runChecks(*s.plugin, a, b, true);
}

std::vector<CheckLine> nodeChecks(const RunSetup& s, const ConformanceOptions& o) {
  SyntheticOptions so;
  so.seconds = std::min(o.max_seconds, o.max_epochs / so.fast_rate_hz);
  if (o.quick) so.seconds = std::min(so.seconds, 5.0);
  const auto inputs = syntheticInputs(s.plugin->ports, so);
  ScratchDir dir;
  const RunRecord a = runNode(s, inputs, dir);
  const RunRecord b = runNode(s, inputs, dir);
  return runChecks(*s.plugin, a, b, false);
}

}  // namespace imanav::conformance::detail
