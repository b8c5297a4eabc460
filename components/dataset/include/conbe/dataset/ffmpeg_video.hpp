#pragma once
// One video file's frames through FFmpeg's libavformat and libavcodec, without OpenCV's videoio.
// videoio brings GStreamer, gphoto2, libdc1394 and imgcodecs (GDAL, GDCM, poppler...) into every
// process that plays a dataset: about 30 MB of conbe-replay's memory (docs/performance.md). The
// pixels are those of cv::VideoCapture with CAP_FFMPEG (tests/unit/recognition/ffmpeg_video_test.cpp
// compares them): the decoded picture converted at its coded size by swscale to BGR24 with
// SWS_BICUBIC, cropped to the frame size, turned by the file's display matrix as OpenCV does.

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace conbe::dataset {

enum class VideoRead {
  Frame,        // the next frame (or packet) came out
  End,          // the file has no more
  Undecodable,  // the next packet did not decode (it is consumed: the following read goes on)
};

class FfmpegVideo {
 public:
  /// Throws std::runtime_error naming `path` when FFmpeg cannot read it, it has no video stream,
  /// or no decoder for its codec.
  explicit FfmpegVideo(const std::string& path);
  ~FfmpegVideo();
  FfmpegVideo(const FfmpegVideo&) = delete;
  FfmpegVideo& operator=(const FfmpegVideo&) = delete;

  /// The frames' size as they come out (after the display matrix's turn).
  [[nodiscard]] int width_px() const;
  [[nodiscard]] int height_px() const;
  /// FFmpeg's codec name ("mjpeg", "h264", ...).
  [[nodiscard]] std::string codec_name() const;

  /// The next frame, decoded and converted to 8-bit BGR, into `bgr` (its buffer reused when it fits).
  VideoRead next_frame(cv::Mat& bgr);
  /// The next packet of the video stream as the file holds it (an MJPEG video's: one JPEG each),
  /// not decoded. A video is read either by frames or by packets, not both.
  VideoRead next_packet(std::vector<uint8_t>& bytes);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace conbe::dataset
