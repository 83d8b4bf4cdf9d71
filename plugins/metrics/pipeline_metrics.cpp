#include "pipeline_metrics.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "imanav/runtime/messages.hpp"

namespace imanav::metrics {

namespace {
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string optional(const std::optional<double>& v) { return v ? number(*v) : "null"; }

std::string channel(const char* name, const nav::ErrorChannelStats& s) {
  return std::string("\"") + name + "_rmse\": " + optional(s.rmse()) + ", \"" + name +
         "_max\": " + (s.count ? number(s.max) : "null") + ", \"" + name +
         "_final\": " + (s.count ? number(s.last) : "null");
}
}  // namespace

PipelineMetrics::PipelineMetrics(std::string name, const std::string& series_path) : name_(std::move(name)) {
  if (series_path.empty()) return;
  series_ = std::fopen(series_path.c_str(), "w");
  if (!series_) throw std::runtime_error("cannot write " + series_path);
  std::fputs("t_s,att_e_rad,att_n_rad,att_u_rad,vel_e_mps,vel_n_mps,vel_u_mps,pos_e_m,pos_n_m,pos_u_m,"
             "attitude_rad,velocity_mps,position_m,horizontal_m\n",
             series_);
}

PipelineMetrics::~PipelineMetrics() { close(); }

void PipelineMetrics::close() {
  if (series_) std::fclose(series_);
  series_ = nullptr;
}

void PipelineMetrics::add(Timestamp t, const nav::NavError& e, bool has_attitude, bool has_velocity) {
  stats_.add(e, has_attitude, has_velocity);
  if (!series_) return;
  // A solution without attitude (gps_only) has no attitude error: NaN, not 0.
  const Eigen::Vector3d a = has_attitude ? e.attitude : Eigen::Vector3d::Constant(std::nan(""));
  const double att = has_attitude ? e.attitude.norm() : std::nan("");
  const Eigen::Vector3d v = has_velocity ? e.velocity : Eigen::Vector3d::Constant(std::nan(""));
  // The text of printf's "%.9f" (time) and "%.9g" (values): std::to_chars
  // with a precision formats exactly as printf does, at a fraction of the cost
  // (this runs at the IMU rate for every pipeline).
  const double values[] = {a.x(), a.y(), a.z(), v.x(), v.y(), v.z(),
                           e.position.x(), e.position.y(), e.position.z(), att, v.norm(),
                           e.position.norm(), e.position.head<2>().norm()};
  char line[512];
  char* const end = line + sizeof line - 1;
  char* p = std::to_chars(line, end, toSeconds(t), std::chars_format::fixed, 9).ptr;
  for (const double v : values) {
    *p++ = ',';
    p = std::to_chars(p, end, v, std::chars_format::general, 9).ptr;
  }
  *p++ = '\n';
  std::fwrite(line, 1, static_cast<std::size_t>(p - line), series_);
}

void PipelineMetrics::countGnss(Timestamp t, std::uint32_t flags) {
  if (flags & kNavGnssAided) ++gnss_aided_;
  if (flags & kNavGnssGateReopened) ++gnss_reopened_;
  if (flags & kNavGnssBeforeArmed) ++gnss_before_armed_;
  if (flags & kNavGnssRejected) {
    ++gnss_rejected_;
    if (first_rejected_ < 0) first_rejected_ = t;
  }
}

std::string PipelineMetrics::json() const {
  // Starts from a string, not "{" + std::string&&: GCC 12 warns falsely
  // (-Wrestrict, GCC bug 105329) inside the inlined insert of that operator+.
  std::string out = "{";
  return out + channel("attitude", stats_.attitude) + ", " + channel("velocity", stats_.velocity) + ", " +
         channel("position", stats_.position) + ", " + channel("horizontal", stats_.horizontal) +
         ", \"samples\": " + std::to_string(stats_.position.count) + ", \"unmatched\": " + std::to_string(unmatched_) +
         ", \"degraded\": " + std::to_string(degraded_) + ", \"gnss_aided\": " + std::to_string(gnss_aided_) +
         ", \"gnss_rejected\": " + std::to_string(gnss_rejected_) + ", \"gnss_reopened\": " +
         std::to_string(gnss_reopened_) + ", \"gnss_before_armed\": " + std::to_string(gnss_before_armed_) +
         ", \"gnss_first_rejected_s\": " + (first_rejected_ < 0 ? "null" : number(toSeconds(first_rejected_))) + "}";
}

}  // namespace imanav::metrics
