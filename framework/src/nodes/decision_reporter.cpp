#include "imanav/nodes/decision_reporter.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>

namespace imanav::nodes {

void requireInitialized(bool initialized, const char* plugin, const std::string& id) {
  if (!initialized) {
    throw std::runtime_error(std::string(plugin) + " '" + id + "' was never initialised: connect its `init` input (e.g. sim.truth -> " +
                             id + ".init), or start it from a joint filter's feedback (initialization: align or config)");
  }
}

HealthStatus healthMessage(const ProducerName& node, Timestamp t, std::uint64_t seq, HealthLevel level, int used,
                           int configured, const char* text) {
  HealthStatus h;
  h.header = {t, seq};
  h.node = node;
  h.level = level;
  h.imus_used = static_cast<std::uint32_t>(used);
  h.imus_configured = static_cast<std::uint32_t>(configured);
  h.text = text;
  return h;
}

void DecisionReporter::configure(const ProducerName& producer, std::shared_ptr<spdlog::logger> log, int health_port,
                                 int imus) {
  producer_ = producer;
  log_ = std::move(log);
  port_ = health_port;
  imus_ = imus;
}

void DecisionReporter::reset() {
  reported_.reset();
  seq_ = 0;
}

bool gnssNoteworthy(const fusion::GnssDecision& d) {
  return d.verdict == fusion::GnssVerdict::kGated || d.verdict == fusion::GnssVerdict::kInvalid ||
         d.verdict == fusion::GnssVerdict::kFilterError || d.recovered || d.before_armed;
}

namespace {

std::array<char, 160> gnssText(const fusion::GnssDecision& d) {
  std::array<char, 160> text{};
  std::snprintf(text.data(), text.size(), "GNSS fix %s: %s", fusion::toString(d.verdict), d.reason.data());
  return text;
}

}  // namespace

void logGnssDecision(spdlog::logger& log, const fusion::GnssDecision& d) {
  if (gnssNoteworthy(d)) log.warn("{:.3f} s: {}", d.t * 1e-9, gnssText(d).data());
}

void logGnssCounts(spdlog::logger& log, const fusion::GnssGateStats& s) {
  const bool notable = s.gated > 0 || s.reopened > 0 || s.before_armed > 0;
  const auto level = notable ? spdlog::level::warn : spdlog::level::info;
  if (s.first_gated_t < 0) {
    log.log(level, "GNSS gate: {} fixes accepted, {} gated, {} re-openings, {} above the gate before it was armed",
            s.accepted, s.gated, s.reopened, s.before_armed);
    return;
  }
  log.log(level,
          "GNSS gate: {} fixes accepted, {} gated, {} re-openings, {} above the gate before it was armed; first gated "
          "fix at {:.3f} s: NIS {:.2f} > gate {:.2f}",
          s.accepted, s.gated, s.reopened, s.before_armed, s.first_gated_t * 1e-9, s.first_gated_nis,
          s.first_gated_threshold);
}

void DecisionReporter::gnss(const fusion::GnssDecision& d, Timestamp t, int used, Output& out) {
  if (!gnssNoteworthy(d)) return;
  emit(t, used, gnssText(d).data(), out);
}

void DecisionReporter::exclusion(Timestamp t, int used, int imu, const fusion::ImuHealth& h, Output& out) {
  std::array<char, 160> text{};
  std::snprintf(text.data(), text.size(), "IMU %d excluded (%s): %s", imu, fusion::toString(h.reason), h.detail.data());
  emit(t, used, text.data(), out);
}

void DecisionReporter::emit(Timestamp t, int used, const char* text, Output& out) {
  log_->warn("{:.3f} s: {}", t * 1e-9, text);
  out.emit(port_, Message(healthMessage(producer_, t, seq_++, HealthLevel::Degraded, used, imus_, text)));
}

}  // namespace imanav::nodes
