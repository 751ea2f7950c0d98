// A content filter for robot-keyed topics whose first member is
// `@key unsigned short robot_id` (SensorFrame): it reads the id straight
// from the serialized sample (CDR, right after the 4-byte encapsulation
// header) instead of deserialising the sample, so writer-side filtering
// costs a few nanoseconds per reader. Fast DDS's default DDS-SQL filter
// deserialises the whole sample through dynamic types per reader, which
// made one 88x60 tick take milliseconds.
//
// Filter class kRobotIdFilterClass, expression kRobotIdFilterExpression,
// one parameter: the robot wire id (0..5). Any other expression or a bad
// parameter is refused (RETCODE_BAD_PARAMETER).
#pragma once

#include <memory>

#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace legged::dds {

inline constexpr const char* kRobotIdFilterClass = "LEGGED_ROBOT_ID";
inline constexpr const char* kRobotIdFilterExpression = "robot_id";

std::unique_ptr<eprosima::fastdds::dds::IContentFilterFactory> make_robot_id_filter_factory();

// The robot id of a serialized sample, or -1 when the payload is too short
// or its encapsulation is unknown. Exposed for tests.
int robot_id_of_payload(const unsigned char* data, unsigned length);

}  // namespace legged::dds
