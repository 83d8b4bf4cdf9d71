#include "imanav/dds/stream_reader.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cinttypes>
#include <cstdio>
#include <thread>
#include <vector>

#include <dds/dds.h>

#include "event_ring.hpp"
#include "imanav/dds/sample_codec.hpp"
#include "imanav/dds/native_qos.hpp"
#include "imanav/dds/retcode.hpp"
#include "topic_entity.hpp"
#include "writer_table.hpp"

namespace imanav::dds {

namespace {

constexpr std::size_t kBatch = 32;

constexpr std::uint32_t kStatusMask = DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS | DDS_LIVELINESS_CHANGED_STATUS |
                                      DDS_SUBSCRIPTION_MATCHED_STATUS | DDS_REQUESTED_DEADLINE_MISSED_STATUS |
                                      DDS_SAMPLE_LOST_STATUS;

// dds_entity_t that deletes itself.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t e) : e_(e) {}
  ~Entity() {
    if (e_ > 0) dds_delete(e_);
  }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  void reset(dds_entity_t e) { e_ = e; }
  dds_entity_t get() const { return e_; }

 private:
  dds_entity_t e_ = 0;
};

}  // namespace

struct StreamReader::State {
  State(Domain& domain, std::string_view topic_name, MessageType message_type, const QosSpec& qos_spec)
      : topic(topic_name), type(message_type), qos(qos_spec), samples(message_type, kBatch), events(2 * kBatch + 8) {
    for (std::size_t i = 0; i < kBatch; ++i) buffers[i] = samples.at(i);
    topic_entity.reset(createTopic(domain, topic, type));
    const NativeQos native(qos);
    const std::string where = "DDS reader on topic '" + topic + "'";
    reader.reset(checkDds(dds_create_reader(domain.participant(), topic_entity.get(), native.get(), nullptr),
                          "cannot create a " + where + " with qos " + qos.describe()));
    checkDds(dds_set_status_mask(reader.get(), kStatusMask), "status mask of the " + where);
    read_condition.reset(
        checkDds(dds_create_readcondition(reader.get(), DDS_ANY_STATE), "read condition of the " + where));
    guard.reset(checkDds(dds_create_guardcondition(domain.participant()), "guard condition of the " + where));
    waitset.reset(checkDds(dds_create_waitset(domain.participant()), "waitset of the " + where));
    checkDds(dds_waitset_attach(waitset.get(), read_condition.get(), 0), "waitset of the " + where);
    checkDds(dds_waitset_attach(waitset.get(), reader.get(), 0), "waitset of the " + where);
    checkDds(dds_waitset_attach(waitset.get(), guard.get(), 0), "waitset of the " + where);
  }

  // A listener call in progress ends before dds_set_listener returns, so
  // `ready` is not called once the state goes.
  ~State() {
    if (ready) dds_set_listener(reader.get(), nullptr);
  }

  // Entities are deleted in reverse order of declaration: waitset first.
  std::string topic;
  MessageType type;
  QosSpec qos;
  Entity topic_entity;
  Entity reader;
  Entity read_condition;
  Entity guard;
  Entity waitset;
  SampleBuffer samples;
  std::array<void*, kBatch> buffers{};
  std::array<dds_sample_info_t, kBatch> infos{};
  EventRing events;
  std::function<void()> ready;  // onDataAvailable()
  WriterTable writers;
  ReaderStats stats;
  std::atomic<bool> interrupted{false};
  bool any_maybe_gone = false;
  std::vector<dds_instance_handle_t> matched;  // publications matched when last looked
  bool accept_only = false;                    // acceptOnly(): one writer's samples only
  std::uint64_t accepted_writer = 0;

  StreamEvent& push(StreamEvent::Kind kind, std::uint64_t writer, std::uint64_t seq) {
    StreamEvent& e = events.push();
    e.kind = kind;
    e.writer = writer;
    e.seq = seq;
    e.missing = 0;
    e.watermark = 0;
    e.text = "";
    return e;
  }

  void pushLost(const WriterRecord& r, const char* how) {
    char text[256];
    std::snprintf(text, sizeof text, "writer %016" PRIx64 " on topic '%s' is gone without END (%s)", r.writer_id,
                  topic.c_str(), how);
    push(StreamEvent::Kind::PublisherLost, r.writer_id, r.next_seq).text = text;
    ++stats.publishers_lost;
  }

  void markMaybeGone(WriterRecord* r) {
    if (r && !r->ended && !r->lost) {
      r->maybe_gone = true;
      any_maybe_gone = true;
    }
  }

  // After the reader was drained: a writer DDS reported gone is lost now
  // that everything it sent before has been handed out.
  void settleMaybeGone() {
    if (!any_maybe_gone) return;
    any_maybe_gone = false;
    for (auto& r : writers.records()) {
      if (!r.maybe_gone) continue;
      r.maybe_gone = false;
      if (r.ended || r.lost) continue;
      r.lost = true;
      pushLost(r, "no live DDS writer: process ended, liveliness lost or writer deleted");
    }
  }

  // A sample that is malformed or of a writer not accepted is refused before
  // its writer is known to the table: it can neither open a writer record
  // (a gap, a lost publisher later) nor move a writer's sequence.
  void onSample(const void* sample, const dds_sample_info_t& info) {
    StreamEnvelope env;
    if (!decodeEnvelope(sample, env)) {
      push(StreamEvent::Kind::Malformed, 0, 0).text = "a sample with an unknown stream kind";
      ++stats.malformed;
      return;
    }
    if (accept_only && env.writer_id != accepted_writer) {
      char text[256];
      std::snprintf(text, sizeof text, "a sample of writer %016" PRIx64 " on topic '%s', which is not its producer",
                    env.writer_id, topic.c_str());
      push(StreamEvent::Kind::Refused, env.writer_id, env.seq).text = text;
      ++stats.refused;
      return;
    }
    if (env.kind == StreamKind::Data) {
      StreamEvent& e = push(StreamEvent::Kind::Data, env.writer_id, env.seq);
      e.channel = env.channel;
      if (const char* problem = decodeMessage(type, sample, e.message)) {
        e.kind = StreamEvent::Kind::Malformed;
        e.text = problem;
        ++stats.malformed;
        return;
      }
    }
    const auto verdict = writers.accept(env.writer_id, info.publication_handle, info.instance_handle, env.seq);
    WriterRecord& rec = *verdict.record;
    if (verdict.verdict == WriterTable::Verdict::Stale) {
      if (env.kind == StreamKind::Data) events.dropBack();
      ++stats.out_of_order;
      return;
    }
    if (verdict.verdict == WriterTable::Verdict::Gap) {
      // The gap goes before the sample after it.
      if (env.kind == StreamKind::Data) {
        StreamEvent& data = push(StreamEvent::Kind::Data, env.writer_id, env.seq);
        data = events.fromBack(1);
        StreamEvent& gap = events.fromBack(1);
        gap.kind = StreamEvent::Kind::Gap;
        gap.text = "";
        gap.missing = verdict.missing;
      } else {
        push(StreamEvent::Kind::Gap, env.writer_id, env.seq).missing = verdict.missing;
      }
      ++stats.gaps;
      stats.missing += verdict.missing;
    }
    rec.maybe_gone = info.instance_state != DDS_IST_ALIVE && !rec.ended;
    if (rec.maybe_gone) any_maybe_gone = true;
    switch (env.kind) {
      case StreamKind::Data:
        ++stats.data;
        // A data sample may carry the watermark that follows it
        // (StreamWriter::write with a watermark): announced after the data.
        if (env.watermark > rec.watermark) {
          rec.watermark = env.watermark;
          push(StreamEvent::Kind::Watermark, env.writer_id, env.seq).watermark = env.watermark;
        }
        break;
      case StreamKind::Watermark:
        rec.watermark = std::max(rec.watermark, env.watermark);
        push(StreamEvent::Kind::Watermark, env.writer_id, env.seq).watermark = env.watermark;
        ++stats.watermarks;
        break;
      case StreamKind::End:
        push(StreamEvent::Kind::End, env.writer_id, env.seq);
        rec.ended = true;
        rec.maybe_gone = false;
        ++stats.ends;
        break;
    }
  }

  // Takes one batch; returns how many samples it took.
  std::size_t take() {
    const dds_return_t n = dds_take(reader.get(), buffers.data(), infos.data(), kBatch, kBatch);
    if (n < 0) throw DdsError("DDS take on topic '" + topic + "': " + dds_strretcode(n));
    for (dds_return_t i = 0; i < n; ++i) {
      const dds_sample_info_t& info = infos[i];
      if (info.valid_data) {
        onSample(buffers[i], info);
      } else if (info.instance_state != DDS_IST_ALIVE) {
        markMaybeGone(writers.byInstance(info.instance_handle));
      }
    }
    if (static_cast<std::size_t>(n) < kBatch) settleMaybeGone();
    return static_cast<std::size_t>(n);
  }

  void pollStatuses() {
    std::uint32_t changes = 0;
    if (dds_get_status_changes(reader.get(), &changes) < 0 || changes == 0) return;
    if (changes & DDS_REQUESTED_INCOMPATIBLE_QOS_STATUS) {
      dds_requested_incompatible_qos_status_t st{};
      dds_get_requested_incompatible_qos_status(reader.get(), &st);
      if (st.total_count_change > 0) {
        stats.qos_incompatible += static_cast<std::uint64_t>(st.total_count_change);
        const std::string text = "incompatible qos on topic '" + topic + "': policy " +
                                 std::string(qosPolicyName(st.last_policy_id)) + " (this reader: " + qos.describe() +
                                 "); " + std::string(qosPolicyRule(st.last_policy_id));
        if (accept_only) {
          push(StreamEvent::Kind::Refused, 0, 0).text = text;
          stats.refused += static_cast<std::uint64_t>(st.total_count_change);
        } else {
          push(StreamEvent::Kind::QosIncompatible, 0, 0).text = text;
        }
      }
    }
    if (changes & DDS_REQUESTED_DEADLINE_MISSED_STATUS) {
      dds_requested_deadline_missed_status_t st{};
      dds_get_requested_deadline_missed_status(reader.get(), &st);
      if (st.total_count_change > 0) {
        stats.deadlines_missed += static_cast<std::uint64_t>(st.total_count_change);
        const WriterRecord* r = writers.byInstance(st.last_instance_handle);
        push(StreamEvent::Kind::DeadlineMissed, r ? r->writer_id : 0, 0);
      }
    }
    if (changes & DDS_SAMPLE_LOST_STATUS) {
      dds_sample_lost_status_t st{};
      dds_get_sample_lost_status(reader.get(), &st);
      if (st.total_count_change > 0) stats.lost_by_dds += static_cast<std::uint64_t>(st.total_count_change);
    }
    if (changes & DDS_LIVELINESS_CHANGED_STATUS) {
      dds_liveliness_changed_status_t st{};
      dds_get_liveliness_changed_status(reader.get(), &st);
      WriterRecord* r = writers.byPublication(st.last_publication_handle);
      if (st.not_alive_count_change > 0) markMaybeGone(r);
      if (st.alive_count_change > 0 && r) r->lost = false;
    }
    if (changes & DDS_SUBSCRIPTION_MATCHED_STATUS) {
      dds_subscription_matched_status_t st{};
      dds_get_subscription_matched_status(reader.get(), &st);
      onMatchedChanged();
    }
  }

  // Writers no longer matched are gone; one that never sent anything is
  // reported at once (writer 0), the others once their data is handed out.
  void onMatchedChanged() {
    std::vector<dds_instance_handle_t> now(matched.size() + 8);
    dds_return_t n = dds_get_matched_publications(reader.get(), now.data(), now.size());
    if (n > static_cast<dds_return_t>(now.size())) {
      now.resize(static_cast<std::size_t>(n));
      n = dds_get_matched_publications(reader.get(), now.data(), now.size());
    }
    if (n < 0) return;
    now.resize(std::min(now.size(), static_cast<std::size_t>(n)));
    bool unknown_gone = false;
    for (const dds_instance_handle_t h : matched) {
      if (std::find(now.begin(), now.end(), h) == now.end() && !writers.byPublication(h)) unknown_gone = true;
    }
    // Its samples may still wait in the reader: take them first, so that they
    // make it known.
    if (unknown_gone) {
      while (take() == kBatch) {
      }
    }
    for (const dds_instance_handle_t h : matched) {
      if (std::find(now.begin(), now.end(), h) != now.end()) continue;
      if (WriterRecord* r = writers.byPublication(h)) {
        markMaybeGone(r);
      } else if (accept_only && (!now.empty() || writers.records().size() > 0)) {
        // Not the producer (another writer is still there, or the producer
        // was seen): a writer that was never accepted cannot be lost.
      } else {
        char text[256];
        std::snprintf(text, sizeof text, "a writer on topic '%s' is gone before it sent anything", topic.c_str());
        push(StreamEvent::Kind::PublisherLost, 0, 0).text = text;
        ++stats.publishers_lost;
      }
    }
    matched.swap(now);
  }

  bool next(StreamEvent& out, std::chrono::nanoseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (events.pop(out)) return true;
      take();
      if (!events.empty()) continue;
      pollStatuses();
      if (any_maybe_gone) take();
      if (!events.empty()) continue;
      if (interrupted.exchange(false)) return false;
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::nanoseconds::zero()) return false;
      const dds_return_t rc = dds_waitset_wait(waitset.get(), nullptr, 0, left.count());
      if (rc < 0) throw DdsError("DDS wait on topic '" + topic + "': " + dds_strretcode(rc));
      dds_set_guardcondition(guard.get(), false);
    }
  }
};

StreamReader::StreamReader(Domain& domain, std::string_view topic, MessageType type, const QosSpec& qos)
    : state_(std::make_unique<State>(domain, topic, type, qos)) {}

StreamReader::~StreamReader() = default;

bool StreamReader::next(StreamEvent& event, std::chrono::nanoseconds timeout) { return state_->next(event, timeout); }

void StreamReader::interrupt() {
  state_->interrupted = true;
  dds_set_guardcondition(state_->guard.get(), true);
}

void StreamReader::onDataAvailable(std::function<void()> ready) {
  State& s = *state_;
  s.ready = std::move(ready);
  dds_listener_t* listener = dds_create_listener(&s);
  dds_lset_data_available(listener, [](dds_entity_t, void* arg) { static_cast<State*>(arg)->ready(); });
  const dds_return_t rc = dds_set_listener(s.reader.get(), listener);
  dds_delete_listener(listener);
  checkDds(rc, "data listener of the DDS reader on topic '" + s.topic + "'");
}

void StreamReader::acceptOnly(std::uint64_t writer_id) {
  state_->accept_only = true;
  state_->accepted_writer = writer_id;
}

int StreamReader::matchedWriters() const {
  const dds_return_t n = dds_get_matched_publications(state_->reader.get(), nullptr, 0);
  return n < 0 ? 0 : static_cast<int>(n);
}

bool StreamReader::waitForWriters(int count, std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (matchedWriters() < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

const ReaderStats& StreamReader::stats() const { return state_->stats; }
const std::string& StreamReader::topic() const { return state_->topic; }
MessageType StreamReader::type() const { return state_->type; }

}  // namespace imanav::dds
