#include "imanav/nodes/time_windows.hpp"

#include <algorithm>
#include <string>

#include "imanav/base/config_error.hpp"

namespace imanav::nodes {

void declareTimeWindowParams(ParamSchema& s, const std::string& what) {
  s.reals("windows").si("s").def(std::vector<double>{}).atLeast(0)
      .help(what + " as flat start, end pairs, e.g. [100, 130, 250, 280]; empty = none");
  s.real("window_start").si("s").def(0.0).atLeast(0).help("periodic windows: start of the first");
  s.real("window_length").si("s").def(0.0).atLeast(0).help("periodic windows: length of each");
  s.real("window_period").si("s").def(0.0).atLeast(0).help("periodic windows: start-to-start interval (>= window_length)");
  s.integer("window_count").def(std::int64_t{0}).in(0, 100000).help("periodic windows: how many; 0 = none");
}

std::vector<TimeWindow> timeWindows(const NodeContext& ctx) {
  const auto& p = ctx.params;
  std::vector<TimeWindow> out;
  const auto& w = p.reals("windows");
  if (w.size() % 2 != 0) {
    throw ConfigError(p.where("windows"), "node '" + ctx.id + "': windows needs start, end pairs, got " +
                                              std::to_string(w.size()) + " numbers",
                      "write e.g. windows: [100, 130, 250, 280]");
  }
  for (std::size_t k = 0; k < w.size(); k += 2) {
    if (!(w[k] < w[k + 1])) {
      throw ConfigError(p.where("windows"), "node '" + ctx.id + "': window " + std::to_string(k / 2) +
                                                " does not end after it starts", "each pair is start < end");
    }
    out.push_back({fromSeconds(w[k]), fromSeconds(w[k + 1])});
  }
  const std::int64_t count = p.integer("window_count");
  if (count > 0) {
    const double length = p.real("window_length"), period = p.real("window_period");
    if (!(length > 0.0)) throw ConfigError(p.where("window_length"), "node '" + ctx.id + "': window_length must be positive");
    if (count > 1 && !(period >= length)) {
      throw ConfigError(p.where("window_period"), "node '" + ctx.id + "': window_period must be at least window_length",
                        "windows of a series must not overlap");
    }
    for (std::int64_t k = 0; k < count; ++k) {
      const double start = p.real("window_start") + static_cast<double>(k) * period;
      out.push_back({fromSeconds(start), fromSeconds(start + length)});
    }
  }
  std::sort(out.begin(), out.end(), [](const TimeWindow& a, const TimeWindow& b) { return a.start < b.start; });
  return out;
}

}  // namespace imanav::nodes
