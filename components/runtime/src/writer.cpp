#include "writer.hpp"

#include "dds_entities.hpp"

#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"

namespace conbe::rt::detail {

namespace dds = eprosima::fastdds::dds;

WriterImpl::WriterImpl(dds::DataWriter* writer, std::string topic, Convert convert)
    : writer_(writer), topic_(std::move(topic)), convert_(std::move(convert)) {}

bool WriterImpl::write(const void* sample) {
  bool ok = false;
  if (!convert_) {
    ok = writer_->write(const_cast<void*>(sample));
  } else if (const auto converted = convert_(const_cast<void*>(sample))) {
    ok = writer_->write(converted.get());
  }
  (ok ? written_ : failed_).fetch_add(1);
  return ok;
}

int WriterImpl::matched() const {
  dds::PublicationMatchedStatus status;
  writer_->get_publication_matched_status(status);
  return status.current_count;
}

bool WriterImpl::wait_for_acknowledgments(std::chrono::nanoseconds timeout) const {
  return writer_->wait_for_acknowledgments(dds_duration(timeout)) == ReturnCode_t::RETCODE_OK;
}

void WriterImpl::frame_published(int64_t source_publish_time_ns) {
  if (source_publish_time_ns <= 0 || source_publish_time_ns == last_frame_measured_ns_.exchange(source_publish_time_ns))
    return;
  frame_ages_.add(wall_clock_ns() - source_publish_time_ns);
}

// The accessors node.hpp's templates call (WriterImpl is incomplete there).
bool writer_write(const WriterImpl& writer, const void* sample) { return const_cast<WriterImpl&>(writer).write(sample); }
void writer_frame_published(const WriterImpl& writer, int64_t source_publish_time_ns) {
  const_cast<WriterImpl&>(writer).frame_published(source_publish_time_ns);
}
int writer_matched(const WriterImpl& writer) { return writer.matched(); }
const std::string& writer_topic(const WriterImpl& writer) { return writer.topic(); }

}  // namespace conbe::rt::detail
