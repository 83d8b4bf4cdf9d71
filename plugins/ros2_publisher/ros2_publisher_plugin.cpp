// Sink plugin `ros2_publisher` (docs/ros2.md): one producer's navigation
// solutions as ROS 2 topics over Cyclone DDS, without ROS: nav_msgs/Odometry
// (pose in the ENU plane of the first solution, twist in the FLU body) and
// sensor_msgs/NavSatFix, and the fusion decisions reported on `health` (IMU
// excluded, GNSS fix gated) as diagnostic_msgs/DiagnosticArray, all stamped
// with the data's time. The domain, shared with the process's other ROS 2
// nodes, is $IMANAV_DDS_DOMAIN (0 by default) with imanav's DDS
// configuration ($IMANAV_DDS_CONFIG, default configs/dds/loopback.xml).
#include <chrono>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "imanav/base/config_error.hpp"
#include "imanav/dds/domain.hpp"
#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "imanav/dds/ros2_names.hpp"
#include "imanav/ros2/diagnostics.hpp"
#include "imanav/ros2/nav_messages.hpp"
#include "imanav/ros2/shared_domain.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace dds = imanav::dds;

// One ROS 2 topic and its writer.
struct Ros2Writer {
  dds_entity_t topic = 0;
  dds_entity_t writer = 0;
  std::string name;  // the ROS 2 topic

  Ros2Writer(dds_entity_t participant, const dds_topic_descriptor_t& desc, const std::string& ros_topic,
             const dds::QosSpec& qos_spec)
      : name(ros_topic) {
    const dds::NativeQos qos(qos_spec);
    const std::string dds_topic = dds::ros2TopicName(ros_topic);
    topic = dds::checkDds(dds_create_topic(participant, &desc, dds_topic.c_str(), qos.get(), nullptr),
                          "ros2_publisher: topic " + dds_topic);
    writer = dds::checkDds(dds_create_writer(participant, topic, qos.get(), nullptr),
                           "ros2_publisher: writer of " + dds_topic);
  }

  int matched() const {
    dds_publication_matched_status_t st{};
    dds::checkDds(dds_get_publication_matched_status(writer, &st), "ros2_publisher: matched readers of " + name);
    return static_cast<int>(st.current_count);
  }

  void write(const void* sample) const {
    const dds_return_t rc = dds_write(writer, sample);
    if (rc < 0) dds::checkDds(rc, "ros2_publisher: writing " + name);  // the message only on failure
  }
};

class Ros2Publisher final : public imanav::Node {
 public:
  void configure(imanav::NodeContext& ctx) override {
    const auto& p = ctx.params;
    id_ = ctx.id;
    log_ = ctx.log;
    producer_ = p.text("producer");
    frame_id_ = p.text("frame_id");
    child_frame_id_ = p.text("child_frame_id");
    wait_s_ = p.real("wait_for_subscribers");
    qos_ = p.text("qos") == "sensor_data" ? dds::QosSpec::ros2SensorData() : dds::QosSpec::ros2Default();
    if (const auto depth = p.integer("depth"); depth == 0) {
      qos_.history = dds::History::KeepAll;
    } else if (depth > 0) {
      qos_.depth = static_cast<int>(depth);
    }
    nav_port_ = ctx.inputPort("nav");
    health_port_ = ctx.inputPort("health");
    diagnostics_ = ctx.inputConnections("health") > 0;
    for (const char* key : {"odometry_topic", "fix_topic", "diagnostics_topic"}) {
      try {
        dds::ros2TopicName(p.text(key));
      } catch (const std::invalid_argument& e) {
        throw imanav::ConfigError(p.where(key), "node '" + id_ + "': " + e.what(),
                                  "a ROS 2 topic such as /imanav/odometry");
      }
    }
    odometry_topic_ = p.text("odometry_topic");
    fix_topic_ = p.text("fix_topic");
    diagnostics_topic_ = p.text("diagnostics_topic");
  }

  void start() override {
    domain_ = imanav::ros2::sharedDomain();
    odometry_.emplace(domain_->participant(), nav_msgs_msg_dds__Odometry__desc, odometry_topic_, qos_);
    fix_.emplace(domain_->participant(), sensor_msgs_msg_dds__NavSatFix__desc, fix_topic_, qos_);
    if (diagnostics_) openDiagnostics();
    odom_msg_ = {};
    odom_msg_.header_.frame_id_ = frame_id_.data();
    odom_msg_.child_frame_id_ = child_frame_id_.data();
    fix_msg_ = {};
    fix_msg_.header_.frame_id_ = child_frame_id_.data();
    log_->info("publishing {} as nav_msgs/Odometry on {} and sensor_msgs/NavSatFix on {} (DDS domain {}, {})",
               producer_.empty() ? std::string("the solutions") : producer_, odometry_topic_, fix_topic_,
               domain_->id(), qos_.describe());
    if (wait_s_ > 0) waitForSubscribers();
  }

  void process(const imanav::Input& in, imanav::Output&) override {
    if (in.port == health_port_) {
      if (!diagnostics_writer_) openDiagnostics();  // connected, though configure() was not told
      diagnostics_writer_->write(&diagnostics_msg_.set(in.as<imanav::HealthStatus>()));
      ++reported_;
      return;
    }
    const auto& n = in.as<imanav::NavSolution>();
    if (!producer_.empty() && n.producer.view() != producer_) return;
    if (owner_.empty()) {
      owner_ = std::string(n.producer.view());
      map_.emplace(n.llh);
      log_->info("{}: map origin at the first solution, lat {:.9f} lon {:.9f} rad, h {:.3f} m", owner_, n.llh.x(),
                 n.llh.y(), n.llh.z());
    } else if (n.producer.view() != owner_) {
      throw std::runtime_error("node '" + id_ + "': publishes the solutions of one producer, got '" +
                               std::string(n.producer.view()) + "' after '" + owner_ +
                               "'; set producer: NAME, or use one ros2_publisher per producer");
    }
    imanav::ros2::toOdometry(n, *map_, odom_msg_);
    imanav::ros2::toNavSatFix(n, fix_msg_);
    odometry_->write(&odom_msg_);
    fix_->write(&fix_msg_);
    ++published_;
  }

  void finish() override {
    // Reliable samples still unacknowledged are sent before the writers go.
    if (odometry_ && qos_.reliability == dds::Reliability::Reliable) {
      dds_wait_for_acks(odometry_->writer, DDS_SECS(5));
      dds_wait_for_acks(fix_->writer, DDS_SECS(5));
    }
    if (diagnostics_writer_) dds_wait_for_acks(diagnostics_writer_->writer, DDS_SECS(5));
    log_->info("{} solutions published, {} decisions as diagnostics", published_, reported_);
  }

  void stop() override {
    diagnostics_writer_.reset();
    fix_.reset();
    odometry_.reset();
    domain_.reset();  // the last ROS 2 node of the process deletes the participant
  }

 private:
  void openDiagnostics() {
    diagnostics_writer_.emplace(domain_->participant(), diagnostic_msgs_msg_dds__DiagnosticArray__desc,
                                diagnostics_topic_, dds::QosSpec::ros2Default());
  }

  void waitForSubscribers() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s_);
    while (odometry_->matched() == 0 || fix_->matched() == 0 || (diagnostics_writer_ && diagnostics_writer_->matched() == 0)) {
      if (std::chrono::steady_clock::now() >= deadline) {
        log_->warn("not every topic has a subscriber after {} s: publishing anyway", wait_s_);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  std::string id_;
  std::string producer_;
  std::string owner_;
  std::string frame_id_;
  std::string child_frame_id_;
  std::string odometry_topic_;
  std::string fix_topic_;
  std::string diagnostics_topic_;
  int nav_port_ = 0;
  int health_port_ = 1;
  bool diagnostics_ = false;
  double wait_s_ = 0;
  dds::QosSpec qos_;
  std::shared_ptr<spdlog::logger> log_;
  std::shared_ptr<dds::Domain> domain_;
  std::optional<Ros2Writer> odometry_;
  std::optional<Ros2Writer> fix_;
  std::optional<Ros2Writer> diagnostics_writer_;
  std::optional<imanav::nav::LocalFrame> map_;
  nav_msgs_msg_dds__Odometry_ odom_msg_{};
  sensor_msgs_msg_dds__NavSatFix_ fix_msg_{};
  imanav::ros2::DiagnosticsMessage diagnostics_msg_;
  std::uint64_t published_ = 0;
  std::uint64_t reported_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ros2_publisher";
  d.kind = imanav::PluginKind::Sink;
  d.version = "0.2.0";
  d.summary = "Publishes one producer's solutions as ROS 2 nav_msgs/Odometry and sensor_msgs/NavSatFix, and decisions as diagnostics, over DDS (docs/ros2.md)";
  auto& s = d.params;
  s.text("producer").def(std::string()).help("publish only this producer's solutions; empty: the first producer seen (one only)");
  s.text("odometry_topic").def(std::string("/imanav/odometry")).help("ROS 2 topic of the nav_msgs/Odometry (DDS topic rt/...)");
  s.text("fix_topic").def(std::string("/imanav/fix")).help("ROS 2 topic of the sensor_msgs/NavSatFix (DDS topic rt/...)");
  s.text("diagnostics_topic").def(std::string("/diagnostics"))
      .help("ROS 2 topic of the diagnostic_msgs/DiagnosticArray of the decisions on `health` (default QoS); only with health connected");
  s.text("frame_id").def(std::string("map"))
      .help("Odometry header.frame_id: the ENU plane at the first solution (REP-105 map)");
  s.text("child_frame_id").def(std::string("base_link"))
      .help("Odometry child_frame_id (the FLU body, REP-103) and the NavSatFix frame_id");
  s.text("qos").def(std::string("default")).oneOf({"default", "sensor_data"})
      .help("ROS 2 QoS profile: default (reliable, keep_last 10, volatile) or sensor_data (best_effort, keep_last 5)");
  s.integer("depth").def(std::int64_t{-1}).in(-1, 100000)
      .help("history depth of the Odometry and NavSatFix writers; -1: the profile's (default 10, sensor_data 5); 0: keep_all "
            "(with default QoS a subscriber that falls behind slows the run down instead of missing samples)");
  s.real("wait_for_subscribers").si("s").def(0.0).in(0, 600)
      .help("before the first message, wait up to this long for a subscriber on every topic published (volatile: late ones miss samples); 0: no wait");
  d.ports = {imanav::PortSpec::inputs("nav", imanav::MessageType::Nav, "solutions (of one producer, or filtered by producer)"),
             imanav::PortSpec::inputs("health", imanav::MessageType::Health,
                                      "fusion decisions (IMU excluded, fix gated) published as diagnostics", false)};
  d.create_node = [] { return std::make_unique<Ros2Publisher>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
