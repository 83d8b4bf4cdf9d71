// Source plugin `ros2_navsatfix` (docs/ros2.md, "The sources"): the
// sensor_msgs/NavSatFix samples of a ROS 2 topic as the GNSS fixes a file
// source emits: latitude and longitude in radians, ellipsoidal height, the
// 1-sigma ENU position from the covariance's diagonal (or
// unknown_position_sigma), no velocity, stamped with the header's data
// time (imanav/ros2/sensor_messages.hpp). A fix with STATUS_NO_FIX is not
// used: skipped, logged (the first 10) and counted. The order against the
// IMU source is the executors': they merge sources by their next time
// stamps (watermarks in the threaded executor), so a fix stamped t reaches
// a consumer exactly where a file replay puts it.
#include <memory>
#include <optional>

#include "imanav/ros2/sensor_messages.hpp"
#include "imanav/ros2/shared_domain.hpp"
#include "imanav/ros2/source_node.hpp"
#include "imanav/runtime/plugin.hpp"

namespace {

namespace ros2 = imanav::ros2;
using imanav::Timestamp;

class Ros2NavSatFix final : public imanav::SourceNode {
 public:
  void configure(imanav::NodeContext& ctx) override {
    node_ = "node '" + ctx.id + "'";
    log_ = ctx.log;
    topic_ = ros2::topicParams(ctx, "topic").front();
    settings_ = ros2::sourceSettings(ctx);
    const auto& sigma = ctx.params.reals("unknown_position_sigma");
    if (sigma.size() != 3) {
      throw imanav::ConfigError(ctx.params.where("unknown_position_sigma"),
                                node_ + ": unknown_position_sigma takes 3 values (E, N, U)", "e.g. [5, 5, 10]");
    }
    unknown_sigma_ = {sigma[0], sigma[1], sigma[2]};
    gnss_port_ = ctx.outputPort("gnss");
  }

  void start() override {
    domain_ = ros2::sharedDomain();
    sub_.emplace(domain_->participant(), sensor_msgs_msg_dds__NavSatFix__desc, topic_, settings_.qos,
                 settings_.buffer_samples, settings_.end);
    order_.emplace(node_, topic_, settings_.time_origin);
    head_.reset();
    ended_ = false;
    emitted_ = no_fix_ = unknown_covariance_ = 0;
    log_->info("subscribed to sensor_msgs/NavSatFix on {} (DDS domain {}, {} up to {} samples)", topic_, domain_->id(),
               settings_.qos.describe(), settings_.buffer_samples);
  }

  std::optional<Timestamp> nextTime() override {
    while (!head_ && !ended_) fill();
    if (!head_) return std::nullopt;
    return head_->header.t;
  }

  void emitNext(imanav::Output& out) override {
    head_->header.seq = emitted_++;
    out.emit(gnss_port_, imanav::Message(*head_));
    head_.reset();
  }

  void finish() override {
    log_->info("{}: {} fixes received, {} used, {} without a fix (STATUS_NO_FIX) not used, {} with an unknown "
               "covariance (unknown_position_sigma)",
               topic_, sub_ ? sub_->taken() : 0, emitted_, no_fix_, unknown_covariance_);
    if (sub_ && sub_->rejected() > 0) {
      log_->warn("{}: {} samples lost: the buffer (buffer_samples {}) was full", topic_, sub_->rejected(),
                 settings_.buffer_samples);
    }
  }

  void stop() override {
    sub_.reset();
    domain_.reset();
  }

 private:
  // One sample taken: a usable fix becomes the head; one without a fix is
  // counted; the end of the stream sets ended_.
  void fill() {
    if (!ros2::waitForSample(*sub_, *log_)) {
      ended_ = true;
      return;
    }
    const auto& msg = *static_cast<const sensor_msgs_msg_dds__NavSatFix_*>(sub_->sample());
    const Timestamp t = order_->next(msg.header_.stamp_);
    if (const std::string problem = ros2::navSatFixProblem(msg); !problem.empty()) order_->fail(msg.header_.stamp_, problem);
    if (!ros2::hasFix(msg)) {
      if (++no_fix_ <= 10) {
        log_->warn("{} sample {} at {:.9f} s: STATUS_NO_FIX, not used{}", topic_, order_->index(),
                   imanav::toSeconds(t), no_fix_ == 10 ? " (further ones are only counted)" : "");
      }
      return;
    }
    if (msg.position_covariance_type_ == sensor_msgs_msg_dds__NavSatFix_Constants_COVARIANCE_TYPE_UNKNOWN_) {
      ++unknown_covariance_;
    }
    head_ = ros2::fromNavSatFix(msg, t, unknown_sigma_);
  }

  std::string node_;
  std::string topic_;
  std::shared_ptr<spdlog::logger> log_;
  ros2::SourceSettings settings_;
  Eigen::Vector3d unknown_sigma_ = Eigen::Vector3d::Zero();
  std::shared_ptr<imanav::dds::Domain> domain_;
  std::optional<ros2::Subscription> sub_;
  std::optional<ros2::StampOrder> order_;
  std::optional<imanav::GnssFix> head_;
  bool ended_ = false;
  std::uint64_t emitted_ = 0, no_fix_ = 0, unknown_covariance_ = 0;
  int gnss_port_ = 0;
};

imanav::PluginDescriptor describe() {
  imanav::PluginDescriptor d;
  d.name = "ros2_navsatfix";
  d.kind = imanav::PluginKind::Source;
  d.version = "0.1.0";
  d.summary = "Subscribes to a ROS 2 sensor_msgs/NavSatFix topic over DDS and emits its fixes as GNSS fixes (docs/ros2.md)";
  auto& s = d.params;
  s.text("topic").def(std::string("/gnss/fix")).help("ROS 2 topic of sensor_msgs/NavSatFix (DDS topic rt/...)");
  s.reals("unknown_position_sigma").si("m").def(std::vector<double>{5.0, 5.0, 10.0}).atLeast(0)
      .help("1-sigma E N U position of a fix with COVARIANCE_TYPE_UNKNOWN (other fixes: the covariance's diagonal)");
  ros2::declareSourceParams(s, "sensor_data");
  d.ports = {imanav::PortSpec::output("gnss", imanav::MessageType::Gnss,
                                      "fixes with a position (STATUS_NO_FIX ones are not used), no velocity")};
  d.create_node = [] { return std::make_unique<Ros2NavSatFix>(); };
  return d;
}

}  // namespace

IMANAV_PLUGIN(describe)
