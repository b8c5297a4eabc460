#include "conbe/dataset/frame_source.hpp"

#include "conbe/dataset/ffmpeg_video.hpp"
#include "conbe/vision/image_codecs.hpp"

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

FrameSource::FrameSource(const Manifest& manifest, const CameraStream& stream, int64_t max_pixels,
                         conbe::vision::FrameDecode decode, conbe::vision::ImageSize working)
    : stream_(stream), path_(manifest.path_of(stream.source)), max_pixels_(max_pixels), decode_(decode), working_(working) {
  if (decode_ == conbe::vision::FrameDecode::Reduced) decoding_ = "JPEG files reduced, others in full";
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
  video_.reset();
  try {
    video_ = std::make_unique<FfmpegVideo>(path_);
  } catch (const std::exception& e) {
    throw std::runtime_error("camera '" + stream_.name + "': cannot open " + e.what() + " (unreadable or not a video)");
  }
  const int64_t w = video_->width_px(), h = video_->height_px();
  if (w > 0 && h > 0 && w * h > max_pixels_)
    throw std::runtime_error("camera '" + stream_.name + "': video '" + path_ + "' has " + std::to_string(w) + "x" +
                             std::to_string(h) + " pixel frames, above the limit of " + std::to_string(max_pixels_));
  video_denominator_ = 1;
  if (decode_ != conbe::vision::FrameDecode::Reduced) return;
  const int denominator = conbe::vision::jpeg_scale_denominator({w, h}, working_);
  if (denominator == 1) {
    decoding_ = "in full (" + std::to_string(w) + "x" + std::to_string(h) + " is no more than twice the working size)";
  } else if (video_->codec_name() != "mjpeg") {
    decoding_ = "in full (a reduced decode needs MJPEG; the video is " + video_->codec_name() + ")";
  } else {
    video_denominator_ = denominator;  // its packets, each a JPEG, are decoded by libjpeg at 1/denominator
    decoding_ = "at 1/" + std::to_string(denominator) + " (MJPEG)";
  }
}

FrameStatus FrameSource::read_video_frame(cv::Mat& bgr, uint64_t seq, int& denominator) {
  denominator = video_denominator_;
  const VideoRead read = video_denominator_ > 1 ? video_->next_packet(packet_) : video_->next_frame(bgr);
  if (read == VideoRead::End) {
    if (stream_.frames < 0) return FrameStatus::End;
    last_problem_ = path_ + ": ends before frame " + std::to_string(seq);
    return FrameStatus::Missing;  // the video is shorter than the manifest says
  }
  if (read == VideoRead::Frame && video_denominator_ > 1)
    bgr = conbe::vision::image_codecs().decode(packet_, conbe::vision::color_decode_flag(video_denominator_));
  if (read == VideoRead::Frame && !bgr.empty()) return FrameStatus::Ok;
  last_problem_ = path_ + ": frame " + std::to_string(seq) + " does not decode";
  return FrameStatus::Corrupt;
}

FrameSource::FrameSource(FrameSource&&) noexcept = default;
FrameSource& FrameSource::operator=(FrameSource&&) noexcept = default;
FrameSource::~FrameSource() = default;

void FrameSource::rewind() { open(); }

FrameStatus FrameSource::next(cv::Mat& bgr, uint64_t& seq) {
  if (stream_.frames >= 0 && next_seq_ >= static_cast<uint64_t>(stream_.frames)) return FrameStatus::End;
  seq = next_seq_;
  FrameStatus status = FrameStatus::Ok;
  last_problem_.clear();
  std::string where = path_;
  int denominator = 1;
  if (stream_.kind() == SourceKind::ImageSequence) {
    const std::string file = sequence_file(path_, seq);
    where = file;
    if (!std::filesystem::exists(file)) {
      if (stream_.frames < 0) return FrameStatus::End;  // unknown length: the first gap ends it
      status = FrameStatus::Missing;
      last_problem_ = file + ": no such file";
    } else {
      const bool reduced = decode_ == conbe::vision::FrameDecode::Reduced;
      conbe::vision::BoundedImage image =
          conbe::vision::read_bounded_image(file, max_pixels_, reduced ? std::optional(working_) : std::nullopt);
      bgr = std::move(image.bgr);
      denominator = image.scale_denominator;
      if (image.status != conbe::vision::ImageReadStatus::Ok) {
        status = FrameStatus::Corrupt;
        last_problem_ = file + ": " + image.problem;
      }
    }
  } else {
    status = read_video_frame(bgr, seq, denominator);
    if (status == FrameStatus::End) return status;
  }
  if (status == FrameStatus::Ok && bgr.type() != CV_8UC3) {
    status = FrameStatus::Corrupt;
    last_problem_ = where + ": not an 8-bit colour image";
  }
  const auto expected = conbe::vision::scaled_size({stream_.width_px, stream_.height_px}, denominator);
  if (status == FrameStatus::Ok && stream_.width_px > 0 && (bgr.cols != expected.width_px || bgr.rows != expected.height_px)) {
    status = FrameStatus::Corrupt;
    last_problem_ = where + ": " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + " pixels" +
                    (denominator > 1 ? " at 1/" + std::to_string(denominator) : std::string()) + ", the manifest says " +
                    std::to_string(stream_.width_px) + "x" + std::to_string(stream_.height_px);
  }
  ++next_seq_;
  return status;
}

}  // namespace conbe::dataset
