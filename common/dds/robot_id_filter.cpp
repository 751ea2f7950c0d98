#include "common/dds/robot_id_filter.h"

#include <cstdlib>
#include <cstring>
#include <string>

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace legged::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

int robot_id_of_payload(const unsigned char* data, unsigned length) {
  if (length < 6) return -1;
  // Encapsulation: 0x00 0x00 CDR big endian, 0x00 0x01 CDR little endian.
  if (data[0] != 0x00 || (data[1] != 0x00 && data[1] != 0x01)) return -1;
  const bool little = data[1] == 0x01;
  return little ? (data[4] | (data[5] << 8)) : ((data[4] << 8) | data[5]);
}

namespace {

class RobotIdFilter final : public fdds::IContentFilter {
 public:
  explicit RobotIdFilter(int id) : id_(id) {}
  virtual ~RobotIdFilter() = default;
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const override {
    return robot_id_of_payload(payload.data, payload.length) == id_;
  }

 private:
  int id_;
};

class RobotIdFilterFactory : public fdds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char*, const char*, const fdds::TopicDataType*, const char* expression,
                                     const ParameterSeq& parameters, fdds::IContentFilter*& instance) override {
    if (expression == nullptr || std::strcmp(expression, kRobotIdFilterExpression) != 0 ||
        parameters.length() != 1) {
      return ReturnCode_t::RETCODE_BAD_PARAMETER;
    }
    char* end = nullptr;
    const long id = std::strtol(parameters[0], &end, 10);
    if (end == parameters[0] || *end != '\0' || id < 0 || id > 65535) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    delete static_cast<RobotIdFilter*>(instance);  // an update replaces the old instance
    instance = new RobotIdFilter(static_cast<int>(id));
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, fdds::IContentFilter* instance) override {
    delete static_cast<RobotIdFilter*>(instance);
    return ReturnCode_t::RETCODE_OK;
  }
};

}  // namespace

std::unique_ptr<fdds::IContentFilterFactory> make_robot_id_filter_factory() {
  return std::make_unique<RobotIdFilterFactory>();
}

}  // namespace legged::dds
