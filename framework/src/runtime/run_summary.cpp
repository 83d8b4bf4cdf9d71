#include "imanav/runtime/run_summary.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "imanav/base/config_reader.hpp"

namespace imanav {

RunSummary readRunSummary(const std::string& path) {
  // JSON is valid YAML flow syntax: the one strict YAML reader reads it.
  const ConfigMap root(ConfigNode::loadFile(path), "run summary");
  if (!root.has("pipelines")) root.fail(nullptr, "not a run summary (no \"pipelines\" object)");
  const ConfigMap pipelines = root.map("pipelines");
  RunSummary s;
  for (const auto& pipeline : pipelines.node()->entries()) {
    const ConfigMap values(pipeline.value, "pipeline '" + pipeline.key + "'");
    PipelineSummary ps;
    for (const auto& value : values.node()->entries()) {
      if (value.value->isNull()) continue;
      ps.values[value.key] = configNumber(*value.value);
    }
    s.pipelines[pipeline.key] = ps;
  }
  if (root.has("sweep")) {
    const ConfigMap sweep = root.map("sweep");
    sweep.rejectUnknownKeys({"config_hash", "first_seed", "last_seed"});
    s.sweep = SweepRecord{sweep.text("config_hash"), static_cast<int>(sweep.integer("first_seed")),
                          static_cast<int>(sweep.integer("last_seed"))};
  }
  return s;
}

namespace {
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
}  // namespace

std::string runSummaryJson(const RunSummary& s) {
  std::string out = "{\"pipelines\": {";
  bool first_p = true;
  for (const auto& [name, p] : s.pipelines) {
    out += std::string(first_p ? "" : ", ") + "\"" + name + "\": {";
    first_p = false;
    bool first_v = true;
    for (const auto& [k, v] : p.values) {
      out += std::string(first_v ? "" : ", ") + "\"" + k + "\": " + number(v);
      first_v = false;
    }
    out += "}";
  }
  out += "}";
  if (s.sweep) {
    out += ", \"sweep\": {\"config_hash\": \"" + s.sweep->config_hash + "\", \"first_seed\": " +
           std::to_string(s.sweep->first_seed) + ", \"last_seed\": " + std::to_string(s.sweep->last_seed) + "}";
  }
  return out + "}\n";
}

RunSummary aggregateRuns(const std::vector<RunSummary>& runs) {
  RunSummary out;
  std::map<std::string, std::map<std::string, std::vector<double>>> samples;
  for (const auto& r : runs) {
    for (const auto& [name, p] : r.pipelines) {
      for (const auto& [k, v] : p.values) samples[name][k].push_back(v);
    }
  }
  for (const auto& [name, keys] : samples) {
    PipelineSummary& ps = out.pipelines[name];
    for (const auto& [k, vs] : keys) {
      double mean = 0;
      for (double v : vs) mean += v;
      mean /= static_cast<double>(vs.size());
      double var = 0;
      for (double v : vs) var += (v - mean) * (v - mean);
      ps.values[k] = mean;
      ps.values[k + "_std"] = vs.size() > 1 ? std::sqrt(var / static_cast<double>(vs.size() - 1)) : 0.0;
    }
  }
  return out;
}

std::string formatTable2(const RunSummary& s) {
  // Paper, Table 2 (velocity and position RMSE; the paper states no units).
  const std::map<std::string, std::pair<double, double>> paper = {
      {"gps_only", {50.1183, 17.5023}}, {"single_imu_gps", {2.8559, 19.4724}}, {"three_layer", {1.2754, 13.8255}}};
  std::ostringstream o;
  char buf[64];
  o << "RMSE per pipeline (SI: rad, m/s, m); 'paper' is the paper's Table 2\n";
  std::snprintf(buf, sizeof buf, "%-22s", "metric");
  o << buf;
  for (const auto& [name, p] : s.pipelines) {
    std::snprintf(buf, sizeof buf, " %22s", name.c_str());
    o << buf;
  }
  o << "\n";
  const std::vector<std::pair<std::string, std::string>> rows = {{"attitude_rmse", "attitude [rad]"},
                                                                 {"velocity_rmse", "velocity [m/s]"},
                                                                 {"position_rmse", "position [m]"},
                                                                 {"horizontal_rmse", "horizontal pos. [m]"}};
  for (const auto& [key, label] : rows) {
    std::snprintf(buf, sizeof buf, "%-22s", label.c_str());
    o << buf;
    for (const auto& [name, p] : s.pipelines) {
      auto it = p.values.find(key);
      auto sd = p.values.find(key + "_std");
      if (it == p.values.end()) {
        std::snprintf(buf, sizeof buf, " %22s", "-");
      } else if (sd != p.values.end()) {
        std::snprintf(buf, sizeof buf, " %12.4f +- %7.4f", it->second, sd->second);
      } else {
        std::snprintf(buf, sizeof buf, " %22.4f", it->second);
      }
      o << buf;
    }
    o << "\n";
    if (key == "velocity_rmse" || key == "horizontal_rmse") {
      std::snprintf(buf, sizeof buf, "%-22s", key == "velocity_rmse" ? "  paper velocity" : "  paper position");
      o << buf;
      for (const auto& [name, p] : s.pipelines) {
        auto it = paper.find(name);
        if (it == paper.end()) std::snprintf(buf, sizeof buf, " %22s", "");
        else std::snprintf(buf, sizeof buf, " %22.4f", key == "velocity_rmse" ? it->second.first : it->second.second);
        o << buf;
      }
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace imanav
