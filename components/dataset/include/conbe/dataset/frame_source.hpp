#pragma once
// Reads one camera's frames of a dataset, in order, telling apart the frames that are missing (a
// PNG that is not there, a video shorter than its manifest says) from the corrupt ones (a file that
// does not decode, a frame of the wrong size).

#include "conbe/dataset/manifest.hpp"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace conbe::dataset {

enum class FrameStatus { Ok, Missing, Corrupt, End };

[[nodiscard]] const char* to_string(FrameStatus status);

class FrameSource {
 public:
  /// Opens the stream's source. Throws std::runtime_error with the path when a video cannot be
  /// opened, or an image sequence has no frame at all.
  FrameSource(const Manifest& manifest, const CameraStream& stream);

  /// Reads the next frame into `bgr`; `seq` becomes its sequence number. Missing and Corrupt frames
  /// still advance seq (they are counted, then skipped by the caller).
  FrameStatus next(cv::Mat& bgr, uint64_t& seq);
  /// Back to frame 0 (loop).
  void rewind();

  [[nodiscard]] const CameraStream& stream() const { return stream_; }

 private:
  void open();
  CameraStream stream_;
  std::string path_;  // the video, or the printf pattern of the sequence
  cv::VideoCapture capture_;
  uint64_t next_seq_ = 0;
};

}  // namespace conbe::dataset
