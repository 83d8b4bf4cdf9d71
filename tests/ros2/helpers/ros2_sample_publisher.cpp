// A ROS 2 publisher on Cyclone DDS for the conformance runs of the ROS 2
// source plugins (tests/conformance, conformance.ros2_imu and
// conformance.ros2_navsatfix): the kit runs a source twice and compares the
// runs, so this publishes the same samples once per session, each session
// on a writer of its own that goes away at the end (the source's end of
// stream), the next one created only once the subscribers of the sessions
// before have gone (DCPSSubscription), so it never matches an old one.
//
//   ros2_sample_publisher imu|fix TOPIC SESSIONS
//
// imu: 300 sensor_msgs/Imu samples at 100 Hz of a body at rest; fix: 30
// sensor_msgs/NavSatFix at 1 Hz, the third without a fix (STATUS_NO_FIX).
// Domain $IMANAV_DDS_DOMAIN, configuration $IMANAV_DDS_CONFIG. Reliable,
// keep_all, transient_local; exits 1 when no subscriber comes within 60 s.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "imanav/dds/domain.hpp"
#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/ros2/sensor_messages.hpp"

using namespace imanav;

namespace {

using Clock = std::chrono::steady_clock;

// The keys of the subscriptions of `topic` that are alive (DCPSSubscription).
std::vector<std::string> aliveSubscriptions(dds_entity_t builtin_reader, const std::string& topic) {
  void* samples[64] = {nullptr};
  dds_sample_info_t infos[64];
  const dds_return_t n = dds_read_mask(builtin_reader, samples, infos, 64, 64,
                                       DDS_ANY_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ALIVE_INSTANCE_STATE);
  std::vector<std::string> keys;
  for (dds_return_t i = 0; i < n; ++i) {
    const auto* e = static_cast<const dds_builtintopic_endpoint_t*>(samples[i]);
    if (infos[i].valid_data && topic == e->topic_name) {
      keys.emplace_back(reinterpret_cast<const char*>(e->key.v), sizeof e->key.v);
    }
  }
  if (n > 0) dds_return_loan(builtin_reader, samples, n);
  return keys;
}

bool until(const std::function<bool()>& done) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (!done()) {
    if (Clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

void publishImu(dds_entity_t writer) {
  sensor_msgs_msg_dds__Imu_ m{};
  m.header_.frame_id_ = const_cast<char*>("imu_link");
  for (int k = 0; k < 300; ++k) {
    ImuSample s;
    s.header.t = fromSeconds(0.01 * k);
    s.specific_force = {0.0, 0.0, 9.7936};
    s.angular_rate = {0.0, 6.3e-5, 3.7e-5};
    ros2::toImu(s, m);
    dds::checkDds(dds_write(writer, &m), "write");
  }
}

void publishFix(dds_entity_t writer) {
  sensor_msgs_msg_dds__NavSatFix_ m{};
  m.header_.frame_id_ = const_cast<char*>("gnss");
  for (int k = 0; k < 30; ++k) {
    GnssFix g;
    g.header.t = fromSeconds(k);
    g.llh = {0.5323 + 1e-7 * k, 1.9949, 25.0};
    g.pos_std_enu = {1.0, 1.0, 2.0};
    g.valid = k != 2;
    ros2::toNavSatFix(g, m);
    dds::checkDds(dds_write(writer, &m), "write");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 || (std::strcmp(argv[1], "imu") != 0 && std::strcmp(argv[1], "fix") != 0)) {
    std::fprintf(stderr, "usage: ros2_sample_publisher imu|fix TOPIC SESSIONS\n");
    return 64;
  }
  const bool imu = std::strcmp(argv[1], "imu") == 0;
  const std::string dds_topic = dds::ros2TopicName(argv[2]);
  const int sessions = std::stoi(argv[3]);
  try {
    dds::Domain domain(dds::Domain::idFromEnvironment(0));
    dds::QosSpec spec = dds::QosSpec::replay();
    spec.durability = dds::Durability::TransientLocal;  // nothing lost before the subscriber has discovered us
    const dds::NativeQos qos(spec);
    const dds_entity_t p = domain.participant();
    const dds_entity_t topic = dds::checkDds(
        dds_create_topic(p, imu ? &sensor_msgs_msg_dds__Imu__desc : &sensor_msgs_msg_dds__NavSatFix__desc,
                         dds_topic.c_str(), qos.get(), nullptr),
        "topic");
    const dds_entity_t subscriptions =
        dds::checkDds(dds_create_reader(p, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr), "DCPSSubscription");
    std::vector<std::string> served;  // the subscriptions of the sessions before
    for (int session = 0; session < sessions; ++session) {
      const bool gone = until([&] {
        for (const auto& key : aliveSubscriptions(subscriptions, dds_topic)) {
          if (std::find(served.begin(), served.end(), key) != served.end()) return false;
        }
        return true;
      });
      if (!gone) {
        std::fprintf(stderr, "ros2_sample_publisher: the subscriber of session %d did not go away\n", session);
        return 1;
      }
      const dds_entity_t writer = dds::checkDds(dds_create_writer(p, topic, qos.get(), nullptr), "writer");
      const bool matched = until([&] {
        dds_publication_matched_status_t st{};
        dds_get_publication_matched_status(writer, &st);
        return st.current_count > 0;
      });
      if (!matched) {
        std::fprintf(stderr, "ros2_sample_publisher: no subscriber on %s in session %d\n", argv[2], session);
        return 1;
      }
      imu ? publishImu(writer) : publishFix(writer);
      dds::checkDds(dds_wait_for_acks(writer, DDS_SECS(30)), "acknowledgments");
      for (auto& key : aliveSubscriptions(subscriptions, dds_topic)) served.push_back(std::move(key));
      dds_delete(writer);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ros2_sample_publisher: %s\n", e.what());
    return 1;
  }
  return 0;
}
