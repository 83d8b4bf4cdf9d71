#pragma once
// The DDS domain the ROS 2 nodes of a process share: Cyclone allows one
// domain object per domain id in a process, and a pipeline may hold several
// ROS 2 nodes (ros2_imu, ros2_navsatfix, ros2_publisher). The first node to
// ask creates it ($IMANAV_DDS_DOMAIN, default 0, with imanav's DDS
// configuration $IMANAV_DDS_CONFIG, default configs/dds/loopback.xml); it is
// deleted with the last reference.
#include <memory>

#include "imanav/dds/domain.hpp"

namespace imanav::ros2 {

// Throws like dds::Domain (and std::invalid_argument for a malformed
// $IMANAV_DDS_DOMAIN).
std::shared_ptr<dds::Domain> sharedDomain();

}  // namespace imanav::ros2
