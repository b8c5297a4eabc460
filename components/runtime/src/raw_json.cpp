#include "conbe/runtime/raw_json.hpp"

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <stdexcept>

namespace conbe::rt {

std::string raw_to_json(const std::string& dds_type_name, const RawMessage& msg) {
  const TypeInfo* type = find_type(dds_type_name);
  if (!type) throw std::invalid_argument("the runtime does not know the type " + dds_type_name);
  if (msg.cdr.size() < 4) throw std::invalid_argument("a sample of " + std::to_string(msg.cdr.size()) + " bytes has no CDR header");
  const auto support = type->make_type();
  const auto sample = type->make_sample();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(msg.cdr.size()));
  std::memcpy(payload.data, msg.cdr.data(), msg.cdr.size());
  payload.length = static_cast<uint32_t>(msg.cdr.size());
  payload.encapsulation = msg.cdr[1] == 0 ? CDR_BE : CDR_LE;
  bool decoded = false;
  try {
    decoded = support->deserialize(&payload, sample.get());
  } catch (...) {  // Fast CDR throws when the bytes end early
    decoded = false;
  }
  if (!decoded) throw std::invalid_argument("the bytes do not decode as " + dds_type_name);
  return type->to_json(sample.get());
}

}  // namespace conbe::rt
