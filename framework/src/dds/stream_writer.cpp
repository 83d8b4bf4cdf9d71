#include "imanav/dds/stream_writer.hpp"

#include <stdexcept>
#include <thread>

#include <dds/dds.h>

#include "imanav/dds/writer_id.hpp"
#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "topic_entity.hpp"

namespace imanav::dds {

StreamWriter::StreamWriter(Domain& domain, std::string_view topic, MessageType type, const QosSpec& qos,
                           std::string_view writer_name)
    : topic_(topic), type_(type), writer_id_(writerIdFromName(writer_name)), sample_(type) {
  topic_entity_ = createTopic(domain, topic_, type_);
  const NativeQos native(qos);
  writer_ = dds_create_writer(domain.participant(), topic_entity_, native.get(), nullptr);
  if (writer_ < 0) {
    const dds_return_t rc = writer_;
    dds_delete(topic_entity_);
    checkDds(rc, "cannot create a DDS writer on topic '" + topic_ + "' with qos " + qos.describe());
  }
}

StreamWriter::~StreamWriter() {
  dds_delete(writer_);
  dds_delete(topic_entity_);
}

void StreamWriter::send(StreamKind kind, std::uint32_t channel) {
  encodeEnvelope({writer_id_, seq_, kind, watermark_, channel}, sample_.at(0));
  const dds_return_t rc = dds_write(writer_, sample_.at(0));
  if (rc == DDS_RETCODE_TIMEOUT) {
    throw DdsError("DDS write on topic '" + topic_ + "' blocked for 10 s: a reliable reader does not keep up");
  }
  if (rc < 0) checkDds(rc, "DDS write on topic '" + topic_ + "'");
  ++seq_;
}

void StreamWriter::checkMessage(const Message& message) const {
  if (closed_) throw std::logic_error("write on the closed DDS stream '" + topic_ + "'");
  if (messageType(message) != type_) {
    throw std::invalid_argument("DDS stream '" + topic_ + "' carries " + std::string(messageTypeName(type_)) +
                                ", not " + std::string(messageTypeName(messageType(message))));
  }
  if (header(message).t <= watermark_) {
    throw std::invalid_argument("message at t = " + std::to_string(header(message).t) + " ns on DDS stream '" +
                                topic_ + "' is not after the watermark " + std::to_string(watermark_) + " ns");
  }
}

void StreamWriter::checkWatermark(Timestamp w) const {
  if (closed_) throw std::logic_error("watermark on the closed DDS stream '" + topic_ + "'");
  if (w < watermark_) {
    throw std::invalid_argument("watermark " + std::to_string(w) + " ns on DDS stream '" + topic_ +
                                "' is below the previous one, " + std::to_string(watermark_) + " ns");
  }
}

void StreamWriter::write(const Message& message, std::uint32_t channel) {
  checkMessage(message);
  encodeMessage(message, sample_.at(0));
  send(StreamKind::Data, channel);
}

void StreamWriter::write(const Message& message, std::uint32_t channel, Timestamp watermark) {
  checkMessage(message);
  checkWatermark(watermark);
  encodeMessage(message, sample_.at(0));
  watermark_ = watermark;
  send(StreamKind::Data, channel);
}

void StreamWriter::watermark(Timestamp w) {
  checkWatermark(w);
  watermark_ = w;
  send(StreamKind::Watermark);
}

void StreamWriter::close() {
  if (closed_) return;
  send(StreamKind::End);
  closed_ = true;
}

int StreamWriter::matchedReaders() const {
  const dds_return_t n = dds_get_matched_subscriptions(writer_, nullptr, 0);
  return n < 0 ? 0 : static_cast<int>(n);
}

bool StreamWriter::waitForReaders(int count, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matchedReaders() < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool StreamWriter::waitForAcknowledgments(std::chrono::milliseconds timeout) const {
  return dds_wait_for_acks(writer_, std::chrono::duration_cast<std::chrono::nanoseconds>(timeout).count()) == 0;
}

std::uint32_t StreamWriter::incompatibleReaders(std::string* last_policy) const {
  dds_offered_incompatible_qos_status_t st{};
  if (dds_get_offered_incompatible_qos_status(writer_, &st) < 0) return 0;
  if (last_policy) *last_policy = st.total_count ? std::string(qosPolicyName(st.last_policy_id)) : std::string();
  return st.total_count;
}

}  // namespace imanav::dds
