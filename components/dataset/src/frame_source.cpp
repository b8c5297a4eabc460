#include "conbe/dataset/frame_source.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace conbe::dataset {
namespace {

std::string sequence_file(const std::string& pattern, uint64_t seq) {
  std::vector<char> buffer(pattern.size() + 32);
  // The pattern comes from the manifest and holds one integer conversion (docs/dataset.md).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  std::snprintf(buffer.data(), buffer.size(), pattern.c_str(), static_cast<unsigned long long>(seq));
#pragma GCC diagnostic pop
  return buffer.data();
}

}  // namespace

const char* to_string(FrameStatus status) {
  switch (status) {
    case FrameStatus::Ok: return "ok";
    case FrameStatus::Missing: return "missing";
    case FrameStatus::Corrupt: return "corrupt";
    case FrameStatus::End: return "end";
  }
  return "?";
}

FrameSource::FrameSource(const Manifest& manifest, const CameraStream& stream)
    : stream_(stream), path_(manifest.path_of(stream.source)) {
  if (stream_.kind() == SourceKind::ImageSequence) {
    // The pattern must hold exactly one integer conversion such as %05d.
    const auto first = path_.find('%');
    if (path_.find('%', first + 1) != std::string::npos)
      throw std::runtime_error("camera '" + stream_.name + "': image pattern '" + stream_.source +
                               "' must hold one conversion such as %05d");
    // 'd' conversions take an int, we pass unsigned long long: rewrite to the ll form.
    const auto conv = path_.find_first_of("diu", first);
    if (conv == std::string::npos) throw std::runtime_error("camera '" + stream_.name + "': bad image pattern '" + stream_.source + "'");
    path_ = path_.substr(0, conv) + "llu" + path_.substr(conv + 1);
    bool any = false;
    const long probe = stream_.frames >= 0 ? stream_.frames : 1;
    for (long i = 0; i < probe && i < 64 && !any; ++i) any = std::filesystem::exists(sequence_file(path_, static_cast<uint64_t>(i)));
    if (!any && stream_.frames != 0)
      throw std::runtime_error("camera '" + stream_.name + "': no frame of '" + manifest.path_of(stream_.source) + "' exists");
  }
  open();
}

void FrameSource::open() {
  next_seq_ = 0;
  if (stream_.kind() == SourceKind::ImageSequence) return;
  if (!std::filesystem::exists(path_))
    throw std::runtime_error("camera '" + stream_.name + "': video '" + path_ + "' does not exist");
  capture_.release();
  if (!capture_.open(path_) || !capture_.isOpened())
    throw std::runtime_error("camera '" + stream_.name + "': cannot open video '" + path_ + "' (unreadable or not a video)");
}

void FrameSource::rewind() { open(); }

FrameStatus FrameSource::next(cv::Mat& bgr, uint64_t& seq) {
  if (stream_.frames >= 0 && next_seq_ >= static_cast<uint64_t>(stream_.frames)) return FrameStatus::End;
  seq = next_seq_;
  FrameStatus status = FrameStatus::Ok;
  if (stream_.kind() == SourceKind::ImageSequence) {
    const std::string file = sequence_file(path_, seq);
    if (!std::filesystem::exists(file)) {
      if (stream_.frames < 0) return FrameStatus::End;  // unknown length: the first gap ends it
      status = FrameStatus::Missing;
    } else {
      bgr = cv::imread(file, cv::IMREAD_COLOR);
      if (bgr.empty()) status = FrameStatus::Corrupt;
    }
  } else {
    if (!capture_.read(bgr) || bgr.empty()) {
      if (stream_.frames < 0) return FrameStatus::End;
      status = FrameStatus::Missing;  // the video is shorter than the manifest says
    }
  }
  if (status == FrameStatus::Ok && bgr.type() != CV_8UC3) status = FrameStatus::Corrupt;
  if (status == FrameStatus::Ok && stream_.width_px > 0 &&
      (bgr.cols != stream_.width_px || bgr.rows != stream_.height_px))
    status = FrameStatus::Corrupt;
  ++next_seq_;
  return status;
}

}  // namespace conbe::dataset
