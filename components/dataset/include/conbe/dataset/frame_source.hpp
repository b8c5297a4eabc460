#pragma once
// Reads one camera's frames of a dataset, in order, telling apart the frames that are missing (a
// PNG that is not there, a video shorter than its manifest says) from the corrupt ones (a file that
// does not decode, a frame of the wrong size).

#include "conbe/dataset/manifest.hpp"
#include "conbe/vision/bounded_image.hpp"
#include "conbe/vision/reduced_decode.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace conbe::dataset {

enum class FrameStatus { Ok, Missing, Corrupt, End };

class FfmpegVideo;

[[nodiscard]] const char* to_string(FrameStatus status);

class FrameSource {
 public:
  FrameSource(FrameSource&&) noexcept;
  FrameSource& operator=(FrameSource&&) noexcept;
  ~FrameSource();

  /// Opens the stream's source. Throws std::runtime_error with the path when a video cannot be
  /// opened (or its frames have more than `max_pixels` pixels), or an image sequence has no frame
  /// at all. An image whose header announces more than `max_pixels` is corrupt, and not decoded.
  /// With FrameDecode::Reduced, JPEG frames (an MJPEG video's, JPEG files) decode at the smallest
  /// size still at least `working` (reduced_decode.hpp); other frames decode in full.
  FrameSource(const Manifest& manifest, const CameraStream& stream,
              int64_t max_pixels = conbe::vision::kDefaultMaxImagePixels,
              conbe::vision::FrameDecode decode = conbe::vision::FrameDecode::Full,
              conbe::vision::ImageSize working = {});

  /// Reads the next frame into `bgr`; `seq` becomes its sequence number. Missing and Corrupt frames
  /// still advance seq (they are counted, then skipped by the caller).
  FrameStatus next(cv::Mat& bgr, uint64_t& seq);
  /// Back to frame 0 (loop).
  void rewind();

  [[nodiscard]] const CameraStream& stream() const { return stream_; }
  /// Why the last frame was missing or corrupt ("" after a good one): the file and the reason.
  [[nodiscard]] const std::string& last_problem() const { return last_problem_; }
  /// How the frames decode: "in full", "at 1/8 (MJPEG)", or why a reduced decode was not possible.
  [[nodiscard]] const std::string& decoding() const { return decoding_; }

 private:
  void open();
  FrameStatus read_video_frame(cv::Mat& bgr, uint64_t seq, int& denominator);
  CameraStream stream_;
  std::string path_;  // the video, or the printf pattern of the sequence
  std::unique_ptr<FfmpegVideo> video_;  // a video's frames (ffmpeg_video.hpp: not OpenCV's videoio)
  uint64_t next_seq_ = 0;
  int64_t max_pixels_;
  conbe::vision::FrameDecode decode_;
  conbe::vision::ImageSize working_;
  int video_denominator_ = 1;  // > 1: the video's packets are JPEGs, decoded at 1/this
  std::vector<uint8_t> packet_;
  std::string last_problem_;
  std::string decoding_ = "in full";
};

}  // namespace conbe::dataset
