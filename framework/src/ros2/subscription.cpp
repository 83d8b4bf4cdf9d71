#include "imanav/ros2/subscription.hpp"

#include <memory>
#include <stdexcept>

#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "imanav/dds/ros2_names.hpp"

namespace imanav::ros2 {

namespace {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};

std::string seconds(double s) {
  std::string text = std::to_string(s);
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text + " s";
}

}  // namespace

Subscription::Subscription(dds_entity_t participant, const dds_topic_descriptor_t& type, const std::string& ros_topic,
                           const dds::QosSpec& profile, int buffer_samples, const StreamEnd& end)
    : ros_topic_(ros_topic), dds_topic_(dds::ros2TopicName(ros_topic)), end_(end) {
  dds::QosSpec spec = profile;
  spec.history = dds::History::KeepAll;
  const dds::NativeQos base(spec);
  const std::unique_ptr<dds_qos_t, QosDeleter> qos(dds_create_qos());
  dds_copy_qos(qos.get(), base.get());
  dds_qset_resource_limits(qos.get(), buffer_samples, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  const std::string what = "subscribing to " + ros_topic_ + " (" + dds_topic_ + ", " + type.m_typename + ")";
  try {
    topic_ = dds::checkDds(dds_create_topic(participant, &type, dds_topic_.c_str(), nullptr, nullptr), what + ": topic");
    reader_ = dds::checkDds(dds_create_reader(participant, topic_, qos.get(), nullptr), what + ": reader");
    dds::checkDds(dds_set_status_mask(reader_, DDS_SUBSCRIPTION_MATCHED_STATUS), what + ": status mask");
    readcond_ = dds::checkDds(dds_create_readcondition(reader_, DDS_ANY_STATE), what + ": read condition");
    waitset_ = dds::checkDds(dds_create_waitset(participant), what + ": waitset");
    dds::checkDds(dds_waitset_attach(waitset_, readcond_, 0), what + ": waitset");
    dds::checkDds(dds_waitset_attach(waitset_, reader_, 1), what + ": waitset");
  } catch (...) {
    if (waitset_ > 0) dds_delete(waitset_);
    if (reader_ > 0) dds_delete(reader_);
    if (topic_ > 0) dds_delete(topic_);
    throw;
  }
  started_ = last_sample_ = std::chrono::steady_clock::now();
}

Subscription::~Subscription() {
  releaseLoan();
  dds_delete(waitset_);
  dds_delete(reader_);  // and its read condition
  dds_delete(topic_);
}

void Subscription::releaseLoan() {
  if (!loan_) return;
  dds_return_loan(reader_, &loan_, 1);
  loan_ = nullptr;
}

bool Subscription::takeOne() {
  for (;;) {
    void* buffer = nullptr;
    dds_sample_info_t info;
    const dds_return_t n = dds::checkDds(dds_take(reader_, &buffer, &info, 1, 1), "taking from " + dds_topic_);
    if (n == 0) return false;
    if (info.valid_data) {
      loan_ = buffer;
      ++taken_;
      last_sample_ = std::chrono::steady_clock::now();
      return true;
    }
    dds_return_loan(reader_, &buffer, n);  // an instance state change, no data
  }
}

Subscription::Next Subscription::end(std::string reason) {
  ended_ = true;
  end_reason_ = std::move(reason);
  return Next::End;
}

Subscription::Next Subscription::next(std::chrono::milliseconds slice) {
  releaseLoan();
  if (ended_) return Next::End;
  if (end_.expected_samples > 0 && taken_ >= end_.expected_samples) {
    return end("expected_samples (" + std::to_string(end_.expected_samples) + ") received");
  }
  if (takeOne()) return Next::Sample;
  dds_subscription_matched_status_t st{};
  dds::checkDds(dds_get_subscription_matched_status(reader_, &st), "matched publishers of " + dds_topic_);
  const auto now = std::chrono::steady_clock::now();
  if (!matched_once_ && st.total_count > 0) {
    matched_once_ = true;
    last_sample_ = now;
  }
  if (matched_once_ && st.current_count == 0) {
    // Samples of the last publisher are delivered before its match is dropped.
    if (takeOne()) return Next::Sample;
    return end("every publisher has gone");
  }
  if (!matched_once_ && end_.wait_for_publisher_s > 0 &&
      now - started_ > std::chrono::duration<double>(end_.wait_for_publisher_s)) {
    throw std::runtime_error("no publisher on " + ros_topic_ + " (DDS topic " + dds_topic_ + ") within " +
                             seconds(end_.wait_for_publisher_s) +
                             " (hint: same DDS domain and configuration as the publisher, matching QoS: a reliable "
                             "subscription does not match a best_effort publisher; or raise wait_for_publisher)");
  }
  if (matched_once_ && end_.idle_timeout_s > 0 &&
      now - last_sample_ > std::chrono::duration<double>(end_.idle_timeout_s)) {
    return end("no sample for idle_timeout (" + seconds(end_.idle_timeout_s) + ")");
  }
  dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(slice.count()));
  return takeOne() ? Next::Sample : Next::Waiting;
}

std::uint64_t Subscription::rejected() const {
  dds_sample_rejected_status_t st{};
  if (dds_get_sample_rejected_status(reader_, &st) < 0) return 0;
  return st.total_count;
}

}  // namespace imanav::ros2
