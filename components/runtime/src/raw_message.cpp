#include "conbe/runtime/raw_message.hpp"

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <memory>

namespace conbe::rt {
namespace {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

/// Copies bytes in and out of the payload: the encapsulation header travels with them.
class RawTopicDataType : public dds::TopicDataType {
 public:
  RawTopicDataType(const std::string& name, uint32_t max_size) {
    setName(name.c_str());
    m_typeSize = max_size;
    m_isGetKeyDefined = false;
  }

  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawMessage*>(data)->cdr;
    if (bytes.size() < 4 || bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<uint32_t>(bytes.size());
    payload->encapsulation = bytes[1] == 0 ? CDR_BE : CDR_LE;  // the header's second byte: 0 big, 1 little endian
    return true;
  }

  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<RawMessage*>(data)->cdr.assign(payload->data, payload->data + payload->length);
    return true;
  }

  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<uint32_t>(static_cast<RawMessage*>(data)->cdr.size()); };
  }

  // Fast DDS owns the samples it asks for through these two.
  void* createData() override { return std::make_unique<RawMessage>().release(); }
  void deleteData(void* data) override { std::unique_ptr<RawMessage>(static_cast<RawMessage*>(data)).reset(); }

  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

// A type the runtime does not know: room for a sample this size before Fast DDS reallocates.
constexpr uint32_t kUnknownTypeMaxBytes = 64 * 1024;

}  // namespace

TypeInfo raw_type_info(const std::string& dds_type_name) {
  uint32_t max_size = kUnknownTypeMaxBytes;
  if (const TypeInfo* typed = find_type(dds_type_name)) max_size = typed->make_type()->m_typeSize;
  TypeInfo info;
  info.name = dds_type_name;
  info.raw = true;
  info.make_type = [dds_type_name, max_size] {
    return std::shared_ptr<dds::TopicDataType>(std::make_shared<RawTopicDataType>(dds_type_name, max_size));
  };
  info.make_sample = [] { return std::shared_ptr<void>(std::make_shared<RawMessage>()); };
  info.to_json = nullptr;
  return info;
}

}  // namespace conbe::rt
