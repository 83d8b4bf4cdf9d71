// Topic names and writer ids.
#include <catch2/catch.hpp>

#include "imanav/dds/topic_name.hpp"
#include "imanav/dds/writer_id.hpp"

using namespace imanav::dds;

TEST_CASE("topic names are imanav/<graph>/<node>/<port>, sanitised", "[dds][names]") {
  CHECK(topicName("paper", "ins_0", "nav") == "imanav/paper/ins_0/nav");
  CHECK(topicName("paper", "sim", "imu[3]") == "imanav/paper/sim/imu_3");
  CHECK(topicName("my graph", "ins.0", "out-put") == "imanav/my_graph/ins_0/out_put");
  CHECK(topicName("", "a//b", "...") == "imanav/_/a_b/_");
  CHECK(topicName("g", "n", "[0]") == "imanav/g/n/_0");
  CHECK(isValidTopicName(topicName("ü", "$", "?")));
  CHECK_THROWS_AS(topicName(std::string(300, 'g'), "n", "p"), std::invalid_argument);
}

TEST_CASE("valid topic names", "[dds][names]") {
  CHECK(isValidTopicName("imanav/g/n/p"));
  CHECK_FALSE(isValidTopicName(""));
  CHECK_FALSE(isValidTopicName("1abc"));
  CHECK_FALSE(isValidTopicName("a b"));
  CHECK_FALSE(isValidTopicName("imu[3]"));
  CHECK_FALSE(isValidTopicName(std::string(257, 'a')));
}

TEST_CASE("writer ids are a stable hash of the writer's name", "[dds][names]") {
  CHECK(writerIdFromName("") == 14695981039346656037ull);  // FNV-1a offset basis
  CHECK(writerIdFromName("a") == 0xaf63dc4c8601ec8cull);   // FNV-1a reference value
  CHECK(writerIdFromName("proc/ins_0/nav") == writerIdFromName("proc/ins_0/nav"));
  CHECK(writerIdFromName("proc/ins_0/nav") != writerIdFromName("proc/ins_1/nav"));
}
