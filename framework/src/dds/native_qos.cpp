#include "imanav/dds/native_qos.hpp"

#include <cmath>
#include <new>

namespace imanav::dds {

namespace {
dds_duration_t duration(double seconds) { return static_cast<dds_duration_t>(std::llround(seconds * 1e9)); }
}  // namespace

NativeQos::NativeQos(const QosSpec& spec) : qos_(dds_create_qos()) {
  if (!qos_) throw std::bad_alloc();
  dds_qset_reliability(qos_, spec.reliability == Reliability::Reliable ? DDS_RELIABILITY_RELIABLE
                                                                       : DDS_RELIABILITY_BEST_EFFORT,
                       kMaxWriteBlocking);
  if (spec.history == History::KeepAll) {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_ALL, 0);
    // Bounded memory: a reader that does not keep up holds at most this many
    // samples; the reliable writer then waits (flow control, up to 10 s).
    dds_qset_resource_limits(qos_, kKeepAllSampleLimit, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, spec.depth);
  }
  dds_qset_durability(qos_, spec.durability == Durability::Volatile ? DDS_DURABILITY_VOLATILE
                                                                    : DDS_DURABILITY_TRANSIENT_LOCAL);
  if (spec.durability == Durability::TransientLocal) {
    // What a writer keeps for late joiners follows the durability service
    // history (Cyclone's default keeps 1 sample): make it the stream's history.
    dds_qset_durability_service(qos_, 0, spec.history == History::KeepAll ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                                spec.history == History::KeepAll ? 0 : spec.depth, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  if (spec.deadline_s > 0) dds_qset_deadline(qos_, duration(spec.deadline_s));
  if (spec.liveliness_lease_s > 0) {
    dds_qset_liveliness(qos_, DDS_LIVELINESS_AUTOMATIC, duration(spec.liveliness_lease_s));
  }
}

NativeQos::~NativeQos() { dds_delete_qos(qos_); }

std::string_view qosPolicyName(std::uint32_t policy_id) {
  switch (policy_id) {
    case DDS_DURABILITY_QOS_POLICY_ID: return "durability";
    case DDS_DEADLINE_QOS_POLICY_ID: return "deadline";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "reliability";
    case DDS_HISTORY_QOS_POLICY_ID: return "history";
    case DDS_DESTINATIONORDER_QOS_POLICY_ID: return "destination order";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case DDS_PRESENTATION_QOS_POLICY_ID: return "presentation";
    case DDS_PARTITION_QOS_POLICY_ID: return "partition";
    case DDS_LATENCYBUDGET_QOS_POLICY_ID: return "latency budget";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "data representation";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "type consistency";
    default: return "another policy";
  }
}

std::string_view qosPolicyRule(std::uint32_t policy_id) {
  switch (policy_id) {
    case DDS_RELIABILITY_QOS_POLICY_ID:
      return "a best_effort writer cannot serve a reliable reader: make the writer reliable or the reader best_effort";
    case DDS_DURABILITY_QOS_POLICY_ID:
      return "a volatile writer cannot serve a transient_local reader: give both the same durability";
    case DDS_DEADLINE_QOS_POLICY_ID:
      return "the writer's deadline must be no longer than the reader's (a reader without deadline accepts any)";
    case DDS_LIVELINESS_QOS_POLICY_ID:
      return "the writer's liveliness lease must be no longer than the reader's (a reader without lease accepts any)";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID:
      return "a writer carries another message type on this topic: a topic carries one message type";
    default:
      return "give the writer and the reader of this topic the same qos";
  }
}

}  // namespace imanav::dds
