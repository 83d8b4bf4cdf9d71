#include "imanav/deploy/dds_transport.hpp"

#include <chrono>
#include <optional>
#include <stdexcept>
#include <thread>

#include "imanav/base/config_error.hpp"
#include "imanav/dds/qos.hpp"
#include "imanav/dds/stream_reader.hpp"
#include "imanav/dds/stream_writer.hpp"
#include "imanav/dds/topic_name.hpp"
#include "imanav/dds/writer_id.hpp"
#include "imanav/runtime/executor.hpp"

namespace imanav::deploy {

namespace {

const PortSpec& outputSpec(const NodeInstance& n, int port) {
  int index = 0;
  for (const auto& p : n.plugin->ports) {
    if (p.direction != PortDirection::Output) continue;
    if (index++ == port) return p;
  }
  throw std::out_of_range("no output port #" + std::to_string(port) + " on node '" + n.spec.id + "'");
}

std::string connectionText(const ConnectionSpec& c) { return c.from.str() + " -> " + c.to.str(); }

// The DDS writer of a producing process on a topic; its readers accept no other.
std::string writerName(const std::string& process, const std::string& topic) { return process + "/" + topic; }

dds::QosSpec qosOf(const ConnectionSpec& c) {
  return c.qos ? dds::parseQos(*c.qos, "qos of " + connectionText(c)) : dds::QosSpec::replay();
}

// The last message written is held until the next one, the next watermark
// or the end, so that a watermark right after a message (the usual case: a
// node emits at t, then promises nothing more at or before t) travels in
// the message's own sample. The executor announces a node's watermark once
// its outputs of that time are emitted, so a held message waits no longer.
class DdsSink final : public RemoteSink {
 public:
  DdsSink(dds::Domain& d, const std::string& topic, MessageType type, const dds::QosSpec& q, const std::string& name)
      : writer_(d, topic, type, q, name) {}
  ~DdsSink() override {
    if (!writer_.closed()) close();
  }
  void write(const Message& m, int channel) override {
    if (held_) writer_.write(*held_, held_channel_);
    held_ = m;
    held_channel_ = static_cast<std::uint32_t>(channel);
  }
  void watermark(Timestamp w) override {
    if (held_) {
      writer_.write(*held_, held_channel_, w);
      held_.reset();
    } else {
      writer_.watermark(w);
    }
  }
  void close() override {
    if (writer_.closed()) return;
    if (held_) writer_.write(*held_, held_channel_);
    held_.reset();
    writer_.close();
    writer_.waitForAcknowledgments(std::chrono::seconds(10));  // nothing written is lost on exit
  }
  dds::StreamWriter& writer() { return writer_; }

 private:
  dds::StreamWriter writer_;
  std::optional<Message> held_;
  std::uint32_t held_channel_ = 0;
};

// A writer whose QoS the reader cannot accept is refused, as a rogue's
// would be; but if the producer itself has not been heard from within
// `mismatch_timeout_s` of it, it is most likely the producer, whose graph
// file says another `qos:`, and that is the error (its own process reports
// the mismatch with this reader too).
class DdsSource final : public RemoteSource {
 public:
  DdsSource(dds::Domain& d, const std::string& topic, MessageType type, const dds::QosSpec& q, bool replay,
            std::uint64_t producer, double mismatch_timeout_s)
      : reader_(d, topic, type, q), replay_(replay), mismatch_timeout_(mismatch_timeout_s) {
    reader_.acceptOnly(producer);
  }
  bool next(Event& e, std::chrono::milliseconds timeout) override {
    for (;;) {
      if (!incompatible_.empty() && !producer_seen_ && std::chrono::steady_clock::now() > mismatch_deadline_) {
        throw RuntimeFault("DDS QoS mismatch on " + reader_.topic() + ": " + incompatible_ + ", and no sample of its " +
                           "producer came within " + std::to_string(static_cast<int>(mismatch_timeout_.count())) +
                           " s (give both ends the same `qos:`; docs/distributed.md)");
      }
      if (!reader_.next(event_, timeout)) return false;
      if (event_.kind == dds::StreamEvent::Kind::Data || event_.kind == dds::StreamEvent::Kind::Watermark ||
          event_.kind == dds::StreamEvent::Kind::End) {
        producer_seen_ = true;
      }
      switch (event_.kind) {
        case dds::StreamEvent::Kind::Data:
          e.kind = Event::Kind::Data;
          e.message = event_.message;
          e.channel = static_cast<int>(event_.channel);
          return true;
        case dds::StreamEvent::Kind::Watermark:
          e.kind = Event::Kind::Watermark;
          e.watermark = event_.watermark;
          return true;
        case dds::StreamEvent::Kind::End:
          e.kind = Event::Kind::End;
          return true;
        case dds::StreamEvent::Kind::Gap:
          e.kind = Event::Kind::Gap;
          e.missing = event_.missing;
          e.text = replay_ ? "sequence gap on a reliable stream" : "sequence gap (best effort)";
          return true;
        case dds::StreamEvent::Kind::PublisherLost:
          e.kind = Event::Kind::Lost;
          e.text = std::string(event_.text.view());
          return true;
        case dds::StreamEvent::Kind::QosIncompatible:
          throw RuntimeFault("DDS QoS mismatch on " + reader_.topic() + ": " + std::string(event_.text.view()) +
                             " (give both ends the same `qos:`; docs/distributed.md)");
        case dds::StreamEvent::Kind::Refused:
          // Writer 0: an incompatible writer rather than a sample.
          if (event_.writer == 0 && !producer_seen_ && incompatible_.empty()) {
            incompatible_ = std::string(event_.text.view());
            mismatch_deadline_ = std::chrono::steady_clock::now() +
                                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(mismatch_timeout_);
          }
          [[fallthrough]];
        case dds::StreamEvent::Kind::Malformed:
          e.kind = Event::Kind::Refused;
          e.text = std::string(dds::eventKindName(event_.kind)) + ": " + std::string(event_.text.view());
          return true;
        case dds::StreamEvent::Kind::DeadlineMissed:
          e.kind = Event::Kind::Gap;
          e.missing = 0;
          e.text = std::string(dds::eventKindName(event_.kind)) + ": " + std::string(event_.text.view());
          return true;
      }
    }
  }
  void listen(std::function<void()> ready) override { reader_.onDataAvailable(std::move(ready)); }
  std::string describe() const override { return reader_.topic(); }

 private:
  dds::StreamReader reader_;
  dds::StreamEvent event_;
  bool replay_;
  std::chrono::duration<double> mismatch_timeout_;
  bool producer_seen_ = false;
  std::string incompatible_;  // the first incompatible writer's description, before the producer was seen
  std::chrono::steady_clock::time_point mismatch_deadline_{};
};

}  // namespace

struct DdsTransport::Pending {
  DdsSink* sink;
  int readers;
  std::string what;
};

DdsTransport::DdsTransport(DdsTransportOptions options) : options_(std::move(options)) {
  const std::string config = options_.config_path.empty() ? dds::Domain::defaultConfigPath() : options_.config_path;
  if (config.empty()) {
    throw std::runtime_error("no DDS configuration: configs/dds/loopback.xml not found and $IMANAV_DDS_CONFIG not set");
  }
  domain_ = std::make_unique<dds::Domain>(dds::Domain::idFromEnvironment(0), config);
}

DdsTransport::~DdsTransport() = default;

std::string DdsTransport::topicOf(const Graph& g, int node, int port, int channel) {
  const NodeInstance& n = g.nodes()[static_cast<std::size_t>(node)];
  const std::string name = outputSpec(n, port).name;
  return dds::topicName(g.spec().name, n.spec.id, channel < 0 ? name : name + "[" + std::to_string(channel) + "]");
}

std::unique_ptr<RemoteSink> DdsTransport::makeSink(const Graph& g, int node, int port, int channel,
                                                   const ConnectionSpec& connection, int readers) {
  const NodeInstance& n = g.nodes()[static_cast<std::size_t>(node)];
  const std::string topic = topicOf(g, node, port, channel);
  auto sink = std::make_unique<DdsSink>(*domain_, topic, outputSpec(n, port).type, qosOf(connection),
                                        writerName(options_.process, topic));
  pending_.push_back(std::make_unique<Pending>(
      Pending{sink.get(), readers, topic + " (" + std::to_string(readers) + " reading process(es))"}));
  return sink;
}

std::unique_ptr<RemoteSource> DdsTransport::makeSource(const Graph& g, int node, int port, int channel,
                                                       const ConnectionSpec& connection) {
  const NodeInstance& n = g.nodes()[static_cast<std::size_t>(node)];
  const dds::QosSpec q = qosOf(connection);
  const std::string topic = topicOf(g, node, port, channel);
  // Only the producing process's writer is read: whatever else writes on
  // the topic (another run on the domain, a rogue participant) is refused.
  return std::make_unique<DdsSource>(*domain_, topic, outputSpec(n, port).type, q,
                                     q.reliability == dds::Reliability::Reliable,
                                     dds::writerIdFromName(writerName(processOf(n.spec), topic)),
                                     options_.connect_timeout_s);
}

void DdsTransport::connect() {
  // Writers first wait for every reading process, so that nothing of a
  // reliable stream is written before its readers exist; a reader whose QoS
  // this writer cannot serve is reported at once.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                                std::chrono::duration<double>(options_.connect_timeout_s));
  for (;;) {
    std::string missing;
    for (const auto& p : pending_) {
      dds::StreamWriter& w = p->sink->writer();
      std::string policy;
      if (w.incompatibleReaders(&policy) > 0) {
        throw RuntimeFault("DDS QoS mismatch on " + w.topic() + ": a reader requests what this writer does not offer (" +
                           policy + "); give both ends the same `qos:` (docs/distributed.md)");
      }
      if (w.matchedReaders() < p->readers)
        missing += (missing.empty() ? "" : ", ") + p->what + " seen by " + std::to_string(w.matchedReaders());
    }
    if (missing.empty()) break;
    if (std::chrono::steady_clock::now() > deadline) {
      throw RuntimeFault("process '" + options_.process + "': readers missing after " +
                         std::to_string(static_cast<int>(options_.connect_timeout_s)) + " s on " + missing +
                         " (are all processes of the graph running? imanav launch starts them)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pending_.clear();
}

}  // namespace imanav::deploy
