#pragma once
// Node SDK: observable decisions of a fusion node (PX4's EKF selector,
// ArduPilot's lanes): one health message and one warning per IMU newly
// excluded from the array and per GNSS fix that was not used (or was used
// only by raising the covariance), the GNSS gate's counts at the end of a
// run, and the end-of-run check that a node was initialised at all.
#include <bitset>
#include <cstdint>
#include <memory>
#include <string>

#include <spdlog/logger.h>

#include "imanav/fusion/decisions.hpp"
#include "imanav/fusion/gnss_gate.hpp"
#include "imanav/runtime/node.hpp"

namespace imanav::nodes {

// Without an `init` message the node never produced anything, which is a
// wiring mistake, not an empty result: throws std::runtime_error.
void requireInitialized(bool initialized, const char* plugin, const std::string& id);

// A GNSS decision worth a warning: gated, invalid, refused by the filter,
// or used only by raising the covariance (re-opening, gate not armed).
bool gnssNoteworthy(const fusion::GnssDecision& d);
// Logs it at warn ("<t> s: GNSS fix <verdict>: <reason>") if noteworthy.
void logGnssDecision(spdlog::logger& log, const fusion::GnssDecision& d);
// End of run: the gate's counts and its first gated fix (NIS, threshold);
// warn if a fix was gated or the covariance raised, info otherwise.
void logGnssCounts(spdlog::logger& log, const fusion::GnssGateStats& s);

HealthStatus healthMessage(const ProducerName& node, Timestamp t, std::uint64_t seq, HealthLevel level, int used,
                           int configured, const char* text);

class DecisionReporter {
 public:
  void configure(const ProducerName& producer, std::shared_ptr<spdlog::logger> log, int health_port, int imus);
  void reset();

  // Reports every IMU i in [0, imus) newly excluded; health_of(i) -> const fusion::ImuHealth&.
  template <class HealthOf>
  void exclusions(Timestamp t, int used, HealthOf&& health_of, Output& out) {
    for (int i = 0; i < imus_; ++i) {
      const fusion::ImuHealth& h = health_of(i);
      if (h.included || reported_.test(static_cast<std::size_t>(i))) continue;
      reported_.set(static_cast<std::size_t>(i));
      exclusion(t, used, i, h, out);
    }
  }
  // IMU i is back in the array: a later exclusion is reported again.
  void forget(int i) { reported_.reset(static_cast<std::size_t>(i)); }
  // A fix gated, invalid or refused by the filter, or accepted only by
  // raising the covariance (gnssNoteworthy); other accepted fixes are not reported.
  void gnss(const fusion::GnssDecision& d, Timestamp t, int used, Output& out);

 private:
  void exclusion(Timestamp t, int used, int imu, const fusion::ImuHealth& h, Output& out);
  void emit(Timestamp t, int used, const char* text, Output& out);

  ProducerName producer_;
  std::shared_ptr<spdlog::logger> log_;
  int port_ = 0, imus_ = 0;
  std::bitset<fusion::kMaxImus> reported_;
  std::uint64_t seq_ = 0;
};

}  // namespace imanav::nodes
