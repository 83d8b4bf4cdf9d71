#pragma once
// A QosSpec as Cyclone DDS QoS (the same for writers and readers), and the
// names of the policies Cyclone reports in conflicts. Includes Cyclone DDS's
// headers, which imanav::dds keeps private: for code that writes Cyclone
// entities itself (the ROS 2 plugins, through imanav::ros2).
#include <cstdint>
#include <string_view>

#include <dds/dds.h>

#include "imanav/dds/qos.hpp"

namespace imanav::dds {

// How long a reliable write may block on readers that do not keep up.
inline constexpr dds_duration_t kMaxWriteBlocking = DDS_SECS(10);
// Samples a keep_all writer or reader holds at most (resource limits).
inline constexpr int32_t kKeepAllSampleLimit = 8192;

class NativeQos {
 public:
  explicit NativeQos(const QosSpec& spec);
  ~NativeQos();
  NativeQos(const NativeQos&) = delete;
  NativeQos& operator=(const NativeQos&) = delete;

  const dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// "reliability", "durability", ... for a dds_qos_policy_id_t.
std::string_view qosPolicyName(std::uint32_t policy_id);

// How writer and reader must relate for `policy_id` to match.
std::string_view qosPolicyRule(std::uint32_t policy_id);

}  // namespace imanav::dds
