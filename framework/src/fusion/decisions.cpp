#include "imanav/fusion/decisions.hpp"

namespace imanav::fusion {

const char* toString(GnssVerdict v) {
  switch (v) {
    case GnssVerdict::kNone: return "none";
    case GnssVerdict::kAccepted: return "accepted";
    case GnssVerdict::kGated: return "gated";
    case GnssVerdict::kInvalid: return "invalid";
    case GnssVerdict::kFilterError: return "filter_error";
    case GnssVerdict::kPending: return "pending";
    case GnssVerdict::kNotReady: return "not_ready";
  }
  return "?";
}

const char* toString(ExclusionReason r) {
  switch (r) {
    case ExclusionReason::kNone: return "none";
    case ExclusionReason::kMechanizationFailure: return "mechanization_failure";
    case ExclusionReason::kFilterFailure: return "filter_failure";
    case ExclusionReason::kInnovationOutOfGate: return "innovation_out_of_gate";
    case ExclusionReason::kRelativeErrorThreshold: return "relative_error_threshold";
  }
  return "?";
}

}  // namespace imanav::fusion
