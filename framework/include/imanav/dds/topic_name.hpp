#pragma once
// DDS topic names of imanav streams: imanav/<graph>/<node>/<port>.
//
// DDS allows letters, digits and '_' in topic names (Cyclone DDS also '/',
// which separates the segments here). Each segment is sanitised: every run
// of other characters becomes one '_', and a run at the end of a segment is
// dropped, so the port "imu[3]" becomes "imu_3" and the node "ins.0" becomes
// "ins_0"; an empty segment becomes "_". Different names can therefore map to
// the same topic ("a.b" and "a_b"): whoever assigns topics for a whole graph
// checks that its topic names are distinct. A name longer than 256
// characters (the RTPS limit) is refused.
#include <string>
#include <string_view>

namespace imanav::dds {

inline constexpr std::size_t kMaxTopicNameLength = 256;

// "imu[3]" -> "imu_3"; see the rule above.
std::string sanitizeTopicSegment(std::string_view segment);

// imanav/<graph>/<node>/<port>, each segment sanitised. Throws
// std::invalid_argument when the result is longer than kMaxTopicNameLength.
std::string topicName(std::string_view graph, std::string_view node, std::string_view port);

// True when `name` is non-empty, at most kMaxTopicNameLength long, made of
// letters, digits, '_' and '/', and does not start with a digit.
bool isValidTopicName(std::string_view name);

}  // namespace imanav::dds
