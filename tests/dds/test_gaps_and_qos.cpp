// Sequence gaps, incompatible QoS and missed deadlines, in one process.
#include <catch2/catch.hpp>

#include "dds_test_support.hpp"
#include "sample_messages.hpp"

using namespace imanav;
using namespace imanav::dds;
using namespace std::chrono_literals;
using Kind = StreamEvent::Kind;

TEST_CASE("a writer that skips sequence numbers yields a counted gap", "[dds][gaps]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("skip");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::replay());
  StreamWriter writer(domain, topic, MessageType::Imu, QosSpec::replay(), "skipper");
  REQUIRE(writer.waitForReaders(1, 5s));
  writer.write(test::sampleMessage(MessageType::Imu, 0));
  writer.skipSequenceForTesting(3);
  writer.write(test::sampleMessage(MessageType::Imu, 1));
  writer.write(test::sampleMessage(MessageType::Imu, 2));
  writer.skipSequenceForTesting(1);
  writer.close();

  const Kind expected[] = {Kind::Data, Kind::Gap, Kind::Data, Kind::Data, Kind::Gap, Kind::End};
  const std::uint64_t seqs[] = {0, 4, 4, 5, 7, 7};
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const auto e = test::nextEvent(reader, 5s);
    REQUIRE(e);
    INFO("event " << i << ": " << eventKindName(e->kind));
    CHECK(e->kind == expected[i]);
    CHECK(e->seq == seqs[i]);
    if (e->kind == Kind::Gap) CHECK(e->missing == (i == 1 ? 3u : 1u));
  }
  CHECK(reader.stats().gaps == 2);
  CHECK(reader.stats().missing == 4);
  CHECK(reader.stats().data == 3);
}

TEST_CASE("a keep_last reader that falls behind sees the newest samples and counts the rest", "[dds][gaps]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("overflow");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::realtime(1));
  StreamWriter writer(domain, topic, MessageType::Imu, QosSpec::realtime(1), "fast_sensor");
  REQUIRE(writer.waitForReaders(1, 5s));
  writer.write(test::sampleMessage(MessageType::Imu, 0));
  const auto first = test::nextEvent(reader, 5s);
  REQUIRE(first);
  REQUIRE(first->kind == Kind::Data);
  constexpr int kBurst = 100;  // the reader does not take any of these until the burst is over
  for (int i = 1; i <= kBurst; ++i) writer.write(test::sampleMessage(MessageType::Imu, i));
  const auto gap = test::nextEvent(reader, 5s);
  REQUIRE(gap);
  CHECK(gap->kind == Kind::Gap);
  CHECK(gap->missing == kBurst - 1);
  const auto last = test::nextEvent(reader, 5s);
  REQUIRE(last);
  CHECK(last->kind == Kind::Data);
  CHECK(last->seq == static_cast<std::uint64_t>(kBurst));
  CHECK(test::bitDifference(test::sampleMessage(MessageType::Imu, kBurst), last->message) == "");
  CHECK(reader.stats().missing == kBurst - 1);
}

TEST_CASE("a best_effort writer and a reliable reader are reported incompatible", "[dds][qos_mismatch]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("mismatch");
  StreamReader reader(domain, topic, MessageType::Gnss, QosSpec::replay());
  StreamWriter writer(domain, topic, MessageType::Gnss, QosSpec::realtime(), "best_effort_gnss");
  const auto e = test::nextEvent(reader, 5s);
  REQUIRE(e);
  CHECK(e->kind == Kind::QosIncompatible);
  const std::string text(e->text.view());
  CHECK_THAT(text, Catch::Contains("incompatible qos on topic '" + topic + "': policy reliability"));
  CHECK_THAT(text, Catch::Contains("this reader: reliable, keep_all, volatile"));
  CHECK_THAT(text, Catch::Contains("a best_effort writer cannot serve a reliable reader"));
  CHECK(reader.stats().qos_incompatible == 1);
  CHECK(reader.matchedWriters() == 0);
  CHECK(writer.matchedReaders() == 0);
  std::string policy;
  CHECK(writer.incompatibleReaders(&policy) == 1);
  CHECK(policy == "reliability");
}

TEST_CASE("a writer slower than the reader's deadline is reported", "[dds][qos_mismatch]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("deadline");
  QosSpec qos = QosSpec::realtime();
  qos.deadline_s = 0.1;
  StreamReader reader(domain, topic, MessageType::Nav, qos);
  StreamWriter writer(domain, topic, MessageType::Nav, qos, "slow_nav");
  REQUIRE(writer.waitForReaders(1, 5s));
  writer.write(test::sampleMessage(MessageType::Nav, 0));
  const auto data = test::nextEvent(reader, 5s);
  REQUIRE(data);
  CHECK(data->kind == Kind::Data);
  const auto missed = test::nextEvent(reader, 2s);
  REQUIRE(missed);
  CHECK(missed->kind == Kind::DeadlineMissed);
  CHECK(missed->writer == writerIdFromName("slow_nav"));
  CHECK(reader.stats().deadlines_missed >= 1);
}

TEST_CASE("a writer deleted without END is reported lost after its data", "[dds][gaps]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("deleted");
  StreamReader reader(domain, topic, MessageType::Health, QosSpec::replay());
  {
    StreamWriter writer(domain, topic, MessageType::Health, QosSpec::replay(), "short_lived");
    REQUIRE(writer.waitForReaders(1, 5s));
    for (int i = 0; i < 5; ++i) writer.write(test::sampleMessage(MessageType::Health, i));
  }
  for (int i = 0; i < 5; ++i) {
    const auto e = test::nextEvent(reader, 5s);
    REQUIRE(e);
    CHECK(e->kind == Kind::Data);
  }
  const auto lost = test::nextEvent(reader, 5s);
  REQUIRE(lost);
  CHECK(lost->kind == Kind::PublisherLost);
  CHECK(lost->writer == writerIdFromName("short_lived"));
  CHECK_FALSE(test::nextEvent(reader, 300ms));
}

TEST_CASE("a writer that goes away before sending anything is reported lost", "[dds][gaps]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("silent");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::replay());
  {
    StreamWriter writer(domain, topic, MessageType::Imu, QosSpec::replay(), "silent_writer");
    REQUIRE(writer.waitForReaders(1, 5s));
    CHECK_FALSE(test::nextEvent(reader, 200ms));  // the reader notices the match
  }
  const auto lost = test::nextEvent(reader, 5s);
  REQUIRE(lost);
  CHECK(lost->kind == Kind::PublisherLost);
  CHECK(lost->writer == 0);
  CHECK_THAT(std::string(lost->text.view()), Catch::Contains("gone before it sent anything"));
  CHECK_FALSE(test::nextEvent(reader, 300ms));
}

TEST_CASE("interrupt wakes a waiting reader", "[dds][round_trip]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  StreamReader reader(domain, test::testTopic("interrupt"), MessageType::Imu, QosSpec::replay());
  const auto start = std::chrono::steady_clock::now();
  std::thread waker([&] {
    std::this_thread::sleep_for(100ms);
    reader.interrupt();
  });
  StreamEvent e;
  CHECK_FALSE(reader.next(e, 10s));
  waker.join();
  CHECK(std::chrono::steady_clock::now() - start < 5s);
}

TEST_CASE("a transient_local reader that joins late gets the writer's history", "[dds][qos_mismatch]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("late_joiner");
  QosSpec qos = QosSpec::replay();
  qos.durability = Durability::TransientLocal;
  SECTION("keep_all") {}
  SECTION("keep_last 10") {
    qos.history = History::KeepLast;
    qos.depth = 10;
  }
  StreamWriter writer(domain, topic, MessageType::Gnss, qos, "early_gnss");
  for (int i = 0; i < 5; ++i) writer.write(test::sampleMessage(MessageType::Gnss, i));
  StreamReader reader(domain, topic, MessageType::Gnss, qos);
  for (int i = 0; i < 5; ++i) {
    const auto e = test::nextEvent(reader, 5s);
    REQUIRE(e);
    REQUIRE(e->kind == Kind::Data);
    CHECK(e->seq == static_cast<std::uint64_t>(i));
    CHECK(test::bitDifference(test::sampleMessage(MessageType::Gnss, i), e->message) == "");
  }
  CHECK(reader.stats().gaps == 0);
}

TEST_CASE("a reader of one producer refuses another writer's samples and does not miss it gone", "[dds][gaps]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("foreign");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::replay());
  reader.acceptOnly(writerIdFromName("producer"));
  StreamWriter producer(domain, topic, MessageType::Imu, QosSpec::replay(), "producer");
  {
    StreamWriter foreign(domain, topic, MessageType::Imu, QosSpec::replay(), "foreign");
    REQUIRE(foreign.waitForReaders(1, 5s));
    REQUIRE(producer.waitForReaders(1, 5s));
    for (int i = 0; i < 3; ++i) foreign.write(test::sampleMessage(MessageType::Imu, 100 + i));
    REQUIRE(foreign.waitForAcknowledgments(5s));
    for (int i = 0; i < 3; ++i) {
      const auto e = test::nextEvent(reader, 5s);
      REQUIRE(e);
      CHECK(e->kind == Kind::Refused);
      CHECK(e->writer == writerIdFromName("foreign"));
    }
  }
  // The foreign writer is gone: nothing to report. The producer's stream is
  // whole, its sequence starting at 0 (no gap from the foreign samples).
  for (int i = 0; i < 3; ++i) producer.write(test::sampleMessage(MessageType::Imu, i));
  producer.close();
  const Kind expected[] = {Kind::Data, Kind::Data, Kind::Data, Kind::End};
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const auto e = test::nextEvent(reader, 5s);
    REQUIRE(e);
    INFO("event " << i << ": " << eventKindName(e->kind));
    CHECK(e->kind == expected[i]);
    CHECK(e->writer == writerIdFromName("producer"));
  }
  CHECK_FALSE(test::nextEvent(reader, 300ms));
  CHECK(reader.stats().refused == 3);
  CHECK(reader.stats().publishers_lost == 0);
  CHECK(reader.stats().gaps == 0);
}

TEST_CASE("a reader of one producer refuses an incompatible writer instead of failing", "[dds][qos_mismatch]") {
  Domain domain(test::testDomainId(), test::kLoopbackConfig);
  const std::string topic = test::testTopic("incompatible_rogue");
  StreamReader reader(domain, topic, MessageType::Imu, QosSpec::replay());
  reader.acceptOnly(writerIdFromName("producer"));
  QosSpec best_effort = QosSpec::replay();
  best_effort.reliability = Reliability::BestEffort;
  StreamWriter rogue(domain, topic, MessageType::Imu, best_effort, "rogue");
  const auto e = test::nextEvent(reader, 5s);
  REQUIRE(e);
  CHECK(e->kind == Kind::Refused);
  CHECK(e->writer == 0);
  CHECK_THAT(std::string(e->text.view()), Catch::Contains("policy reliability"));
  CHECK(reader.stats().refused == 1);
}
