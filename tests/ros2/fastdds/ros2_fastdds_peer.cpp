// A ROS 2 node's side of the wire, on eProsima Fast DDS 2.9 (the middleware
// of rmw_fastrtps_cpp) instead of Cyclone DDS: the interoperability tests
// of docs/ros2.md ("Fast DDS interop") run it against imanav.
//
//   ros2_fastdds_peer subscribe --domain D --odometry /ns/odometry --fix /ns/fix --out FILE [--timeout S]
//       receives nav_msgs/Odometry and sensor_msgs/NavSatFix until every
//       publisher of both has gone, writes each message as a CSV line
//       (odom,... / fix,...; doubles in %.17g) to FILE.
//   ros2_fastdds_peer publish --domain D --dataset DIR --imu /ns/imu --fix /ns/fix [--imu-index K] [--timeout S]
//       publishes DIR/imu_K.csv as sensor_msgs/Imu (FLU, rad/s, m/s^2) and
//       DIR/gnss.csv as sensor_msgs/NavSatFix (degrees, ENU covariance m^2)
//       in time order, once both topics have a subscriber; waits until
//       everything is acknowledged, then deletes its writers.
//
// Readers reliable, keep_all, volatile (a reliable ROS 2 profile); writers
// reliable, keep_all, transient_local (a replay publisher). Loopback only:
// the UDPv4 transport on 127.0.0.1 (built-in transports off, so no shared
// memory), no multicast (a metatraffic unicast locator of its own), initial
// peers 127.0.0.1 at the DDSI ports of participant indices 0..19 of the
// domain, its own participant id 40 (--participant-id). With --profile FILE
// the participant is the default profile of that Fast DDS XML file instead
// (configs/dds/fastdds-loopback.xml: the same settings as XML).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "imanav/io/dataset.hpp"
#include "ros2_types.hpp"

#ifdef IMANAV_SANITIZER_BUILD
// Debian's Fast DDS 2.9 deletes an RTPSReader member through a pointer to a
// smaller type (ASan: new-delete-type-mismatch, 64 vs 56 bytes, in
// RTPSReader::~RTPSReader, at the peer's shutdown). That is Fast DDS's, not
// this program's; the check stays on for everything imanav builds.
extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
// Under TSan, Fast DDS 2.9's StatelessWriter::send_nts unlocks a mutex TSan
// never saw locked (Fast DDS's timed mutexes lock through a call TSan does
// not intercept): "unlock of an unlocked mutex", in Fast DDS, in this test
// peer only. Races are still reported.
extern "C" const char* __tsan_default_options() { return "report_mutex_bugs=0"; }
#endif

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using namespace imanav_fastdds;

namespace {

constexpr double kDegreesPerRadian = 180.0 / 3.14159265358979323846;

struct Options {
  std::string mode;
  int domain = 0;
  int participant_id = 40;
  std::string odometry, fix, imu, out, dataset;
  int imu_index = 0;
  double timeout_s = 120;
  std::string profile;  // a Fast DDS XML file: its default participant profile instead of the QoS in code
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "ros2_fastdds_peer: %s\nusage: ros2_fastdds_peer subscribe|publish --domain D ...\n", why.c_str());
  std::exit(64);
}

Options parse(int argc, char** argv) {
  if (argc < 2) usage("no mode");
  Options o;
  o.mode = argv[1];
  if (o.mode != "subscribe" && o.mode != "publish") usage("unknown mode '" + o.mode + "'");
  for (int i = 2; i < argc; i += 2) {
    if (i + 1 >= argc) usage(std::string("no value after ") + argv[i]);
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--domain") o.domain = std::stoi(value);
    else if (key == "--participant-id") o.participant_id = std::stoi(value);
    else if (key == "--odometry") o.odometry = value;
    else if (key == "--fix") o.fix = value;
    else if (key == "--imu") o.imu = value;
    else if (key == "--imu-index") o.imu_index = std::stoi(value);
    else if (key == "--out") o.out = value;
    else if (key == "--dataset") o.dataset = value;
    else if (key == "--timeout") o.timeout_s = std::stod(value);
    else if (key == "--profile") o.profile = value;
    else usage("unknown option " + key);
  }
  if (o.domain < 0 || o.domain > 230) usage("--domain must be 0..230");
  if (o.fix.empty()) usage("--fix is required");
  if (o.mode == "subscribe" && (o.odometry.empty() || o.out.empty())) usage("subscribe needs --odometry and --out");
  if (o.mode == "publish" && (o.imu.empty() || o.dataset.empty())) usage("publish needs --imu and --dataset");
  return o;
}

// DDSI's well-known unicast ports (PB 7400, DG 250, PG 2, d1 10, d3 11).
std::uint32_t metatrafficPort(int domain, int index) { return 7400 + 250 * domain + 10 + 2 * index; }
std::uint32_t userPort(int domain, int index) { return 7400 + 250 * domain + 11 + 2 * index; }

rtps::Locator_t loopback(std::uint32_t port) {
  rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(l, 127, 0, 0, 1);
  l.port = port;
  return l;
}

fdds::DomainParticipantQos loopbackParticipant(const Options& o) {
  fdds::DomainParticipantQos qos;
  qos.name("imanav_fastdds_peer");
  qos.transport().use_builtin_transports = false;  // no shared memory, no default UDP
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  auto& wire = qos.wire_protocol();
  wire.participant_id = o.participant_id;
  // A metatraffic unicast locator of its own: no multicast locator at all.
  wire.builtin.metatrafficUnicastLocatorList.push_back(loopback(metatrafficPort(o.domain, o.participant_id)));
  wire.default_unicast_locator_list.push_back(loopback(userPort(o.domain, o.participant_id)));
  for (int index = 0; index < 20; ++index) {
    if (index != o.participant_id) wire.builtin.initialPeersList.push_back(loopback(metatrafficPort(o.domain, index)));
  }
  return qos;
}

// Transient local: a subscriber that discovers the writer only after the
// first samples were written still gets them.
fdds::DataWriterQos replayWriter(fdds::Publisher* pub) {
  fdds::DataWriterQos q = pub->get_default_datawriter_qos();
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(30, 0);
  q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  // Room for a whole test dataset unacknowledged: write() never has to wait.
  q.resource_limits().max_samples = 100000;
  q.resource_limits().max_samples_per_instance = 100000;
  q.resource_limits().allocated_samples = 1000;
  q.data_sharing().off();
  return q;
}

fdds::DataReaderQos reliableReader(fdds::Subscriber* sub) {
  fdds::DataReaderQos q = sub->get_default_datareader_qos();
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  q.resource_limits().max_samples = 100000;
  q.resource_limits().max_samples_per_instance = 100000;
  q.resource_limits().allocated_samples = 1000;
  q.data_sharing().off();
  return q;
}

std::string ddsTopic(const std::string& ros_topic) { return "rt" + ros_topic; }

using Clock = std::chrono::steady_clock;

class Peer {
 public:
  explicit Peer(const Options& o) : o_(o) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    if (o.profile.empty()) {
      participant_ = factory->create_participant(o.domain, loopbackParticipant(o));
    } else {
      if (factory->load_XML_profiles_file(o.profile) != ReturnCode_t::RETCODE_OK) fail("cannot load " + o.profile);
      participant_ = factory->create_participant(o.domain, factory->get_default_participant_qos());
    }
    if (!participant_) fail("cannot create the Fast DDS participant");
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.timeout_s));
  }
  ~Peer() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }

  fdds::Topic* topic(const std::string& ros_topic, fdds::TypeSupport type) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) fail("cannot register " + type.get_type_name());
    fdds::Topic* t = participant_->create_topic(ddsTopic(ros_topic), type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!t) fail("cannot create the topic " + ddsTopic(ros_topic));
    return t;
  }

  int subscribe() {
    fdds::Subscriber* sub = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    fdds::DataReader* odom = sub->create_datareader(topic(o_.odometry, fdds::TypeSupport(new OdometryType())), reliableReader(sub));
    fdds::DataReader* fix = sub->create_datareader(topic(o_.fix, fdds::TypeSupport(new NavSatFixType())), reliableReader(sub));
    if (!odom || !fix) fail("cannot create the readers");
    std::FILE* out = std::fopen(o_.out.c_str(), "w");
    if (!out) fail("cannot write " + o_.out);
    std::size_t n_odom = 0, n_fix = 0;
    bool matched = false;
    for (;;) {
      n_odom += drainOdometry(odom, out);
      n_fix += drainFix(fix, out);
      fdds::SubscriptionMatchedStatus a, b;
      odom->get_subscription_matched_status(a);
      fix->get_subscription_matched_status(b);
      if (a.current_count > 0 && b.current_count > 0) matched = true;
      if (matched && a.current_count == 0 && b.current_count == 0) break;  // both publishers gone
      if (Clock::now() > deadline_) {
        std::fclose(out);
        fail(matched ? "the publishers did not go away before the timeout" : "no publisher before the timeout");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    n_odom += drainOdometry(odom, out);
    n_fix += drainFix(fix, out);
    std::fclose(out);
    std::printf("ros2_fastdds_peer: received %zu nav_msgs/Odometry and %zu sensor_msgs/NavSatFix\n", n_odom, n_fix);
    return 0;
  }

  int publish() {
    imanav::io::DatasetImuFileReader imu_file(std::filesystem::path(o_.dataset) / ("imu_" + std::to_string(o_.imu_index) + ".csv"),
                                              o_.imu_index);
    imanav::io::DatasetGnssFileReader gnss_file(std::filesystem::path(o_.dataset) / "gnss.csv");
    fdds::Publisher* pub = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriter* imu = pub->create_datawriter(topic(o_.imu, fdds::TypeSupport(new ImuType())), replayWriter(pub));
    fdds::DataWriter* fix = pub->create_datawriter(topic(o_.fix, fdds::TypeSupport(new NavSatFixType())), replayWriter(pub));
    if (!imu || !fix) fail("cannot create the writers");
    for (;;) {  // volatile: publish once both topics have their subscriber
      fdds::PublicationMatchedStatus a, b;
      imu->get_publication_matched_status(a);
      fix->get_publication_matched_status(b);
      if (a.current_count > 0 && b.current_count > 0) break;
      if (Clock::now() > deadline_) fail("no subscriber on " + o_.imu + " and " + o_.fix + " before the timeout");
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    Imu imu_msg;
    imu_msg.header.frame_id = "imu_link";
    imu_msg.orientation_covariance[0] = -1;  // no orientation
    NavSatFix fix_msg;
    fix_msg.header.frame_id = "gnss";
    fix_msg.service = 1;  // SERVICE_GPS
    fix_msg.position_covariance_type = 2;  // COVARIANCE_TYPE_DIAGONAL_KNOWN
    auto next_imu = imu_file.next();
    auto next_fix = gnss_file.next();
    std::size_t n_imu = 0, n_fix = 0;
    while (next_imu || next_fix) {
      if (next_imu && (!next_fix || next_imu->t <= next_fix->t)) {
        imu_msg.header.stamp = stamp(next_imu->t);
        // imanav's RFU sensor axes as ROS's FLU: x forward, y left, z up.
        imu_msg.angular_velocity = {next_imu->gyro.y(), -next_imu->gyro.x(), next_imu->gyro.z()};
        imu_msg.linear_acceleration = {next_imu->accel.y(), -next_imu->accel.x(), next_imu->accel.z()};
        write(imu, &imu_msg, o_.imu);
        ++n_imu;
        next_imu = imu_file.next();
      } else {
        fix_msg.header.stamp = stamp(next_fix->t);
        fix_msg.status = next_fix->valid ? 0 : -1;  // STATUS_FIX, STATUS_NO_FIX
        fix_msg.latitude = next_fix->llh.x() * kDegreesPerRadian;
        fix_msg.longitude = next_fix->llh.y() * kDegreesPerRadian;
        fix_msg.altitude = next_fix->llh.z();
        fix_msg.position_covariance = {};
        for (int i = 0; i < 3; ++i) fix_msg.position_covariance[4 * i] = next_fix->pos_std_enu[i] * next_fix->pos_std_enu[i];
        write(fix, &fix_msg, o_.fix);
        ++n_fix;
        next_fix = gnss_file.next();
      }
    }
    const eprosima::fastrtps::Duration_t wait(60, 0);
    if (imu->wait_for_acknowledgments(wait) != ReturnCode_t::RETCODE_OK ||
        fix->wait_for_acknowledgments(wait) != ReturnCode_t::RETCODE_OK) {
      fail("the samples were not all acknowledged within 60 s");
    }
    pub->delete_datawriter(imu);
    pub->delete_datawriter(fix);
    std::printf("ros2_fastdds_peer: published %zu sensor_msgs/Imu and %zu sensor_msgs/NavSatFix\n", n_imu, n_fix);
    return 0;
  }

 private:
  [[noreturn]] static void fail(const std::string& why) {
    std::fprintf(stderr, "ros2_fastdds_peer: %s\n", why.c_str());
    std::fflush(nullptr);
    std::_Exit(1);
  }

  static Time stamp(std::int64_t t_ns) {
    std::int64_t sec = t_ns / 1'000'000'000, ns = t_ns % 1'000'000'000;
    if (ns < 0) ns += 1'000'000'000, --sec;
    return {static_cast<std::int32_t>(sec), static_cast<std::uint32_t>(ns)};
  }

  static void write(fdds::DataWriter* w, void* msg, const std::string& topic) {
    const ReturnCode_t rc = w->write(msg, fdds::HANDLE_NIL);
    if (rc != ReturnCode_t::RETCODE_OK) fail("writing to " + topic + " failed: return code " + std::to_string(rc()));
  }

  static std::size_t drainOdometry(fdds::DataReader* r, std::FILE* out) {
    std::size_t n = 0;
    Odometry m;
    fdds::SampleInfo info;
    while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::fprintf(out, "odom,%d,%u,%s,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                   m.header.stamp.sec, m.header.stamp.nanosec, m.header.frame_id.c_str(), m.child_frame_id.c_str(),
                   m.position.x, m.position.y, m.position.z, m.orientation.x, m.orientation.y, m.orientation.z,
                   m.orientation.w, m.linear.x, m.linear.y, m.linear.z);
      ++n;
    }
    return n;
  }

  static std::size_t drainFix(fdds::DataReader* r, std::FILE* out) {
    std::size_t n = 0;
    NavSatFix m;
    fdds::SampleInfo info;
    while (r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::fprintf(out, "fix,%d,%u,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%u\n", m.header.stamp.sec,
                   m.header.stamp.nanosec, m.header.frame_id.c_str(), m.status, m.latitude, m.longitude, m.altitude,
                   m.position_covariance[0], m.position_covariance[4], m.position_covariance[8],
                   m.position_covariance_type);
      ++n;
    }
    return n;
  }

  Options o_;
  fdds::DomainParticipant* participant_ = nullptr;
  Clock::time_point deadline_;
};

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  try {
    Peer peer(o);
    return o.mode == "subscribe" ? peer.subscribe() : peer.publish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ros2_fastdds_peer: %s\n", e.what());
    return 1;
  }
}
