#pragma once
// Observable decisions of the engines: why a GNSS fix was used or not, and
// why an IMU was excluded from the array fusion (eq. 22). Fixed-size, no heap.
#include <array>

#include "imanav/time.hpp"

namespace imanav::fusion {

// Largest IMU array any layer is sized for (bit masks of 64 IMUs).
inline constexpr int kMaxImus = 64;

inline constexpr std::size_t kReasonSize = 112;
using Reason = std::array<char, kReasonSize>;

enum class GnssVerdict {
  kNone,         // no fix processed yet
  kAccepted,     // used in the measurement update
  kGated,        // innovation chi-square test failed (eq. 26 innovation)
  kInvalid,      // fix flagged invalid or non-finite
  kFilterError,  // the estimator rejected the update (status in reason)
  kPending,      // newer than the last IMU epoch: held until the IMU catches up
  kNotReady,     // engine not initialised / mechanization not primed
};

const char* toString(GnssVerdict v);

struct GnssDecision {
  Timestamp t = 0;         // the fix's time
  Timestamp epoch_t = -1;  // the IMU epoch at which it was used or refused (-1: at none, e.g. held)
  GnssVerdict verdict = GnssVerdict::kNone;
  double nis = 0.0;        // innovation' S^-1 innovation
  double threshold = 0.0;  // chi-square gate for `dim` degrees of freedom
  int dim = 0;             // measurement size (6 with velocity, 3 without)
  bool recovered = false;     // accepted only by re-opening the gate (GnssGateConfig::reopen_after), P raised
  bool before_armed = false;  // NIS above the gate, accepted as the gate was not armed yet (arm_after), P raised
  bool gate_armed = false;    // the gate could reject this fix
  double covariance_scale = 1.0;  // alpha of the kScale raise of P before the update (1: none)
  Reason reason{};
};

enum class ExclusionReason {
  kNone,
  kMechanizationFailure,  // strapdown returned non-finite / bad time
  kFilterFailure,         // local filter status not ok (NaN, non-PD, numerical)
  kInnovationOutOfGate,   // windowed NIS sum above its chi-square threshold
  kRelativeErrorThreshold,// relative error estimate far from the array median
};

const char* toString(ExclusionReason r);

struct ImuHealth {
  bool included = true;
  ExclusionReason reason = ExclusionReason::kNone;
  Timestamp excluded_at = 0;
  double last_nis = 0.0;         // of the local filter's last update
  double window_nis_sum = 0.0;   // over the detection window
  double window_threshold = 0.0;
  double deviation_ratio = 0.0;  // max over attitude/velocity/position of deviation / threshold
  Reason detail{};
};

}  // namespace imanav::fusion
