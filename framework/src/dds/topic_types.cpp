#include "topic_types.hpp"

#include <array>

#include "error_state_estimate.h"
#include "gnss_fix.h"
#include "health_status.h"
#include "imu_sample.h"
#include "nav_solution.h"

namespace imanav::dds {

namespace {
// Indexed by MessageType, in the order of the Message variant.
const std::array<TopicType, kMessageTypeCount> kTopicTypes = {{
    {&imanav_dds_idl_ImuSampleTopic_desc, sizeof(imanav_dds_idl_ImuSampleTopic)},
    {&imanav_dds_idl_GnssFixTopic_desc, sizeof(imanav_dds_idl_GnssFixTopic)},
    {&imanav_dds_idl_NavSolutionTopic_desc, sizeof(imanav_dds_idl_NavSolutionTopic)},
    {&imanav_dds_idl_ErrorStateEstimateTopic_desc, sizeof(imanav_dds_idl_ErrorStateEstimateTopic)},
    {&imanav_dds_idl_HealthStatusTopic_desc, sizeof(imanav_dds_idl_HealthStatusTopic)},
}};
}  // namespace

const TopicType& topicType(MessageType type) { return kTopicTypes.at(static_cast<std::size_t>(type)); }

}  // namespace imanav::dds
