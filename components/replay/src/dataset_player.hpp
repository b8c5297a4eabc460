#pragma once
// Plays a dataset's cameras merged in stamp order (ties: manifest order), running the vision library
// on each frame (CameraFrameProcessor, the same code as conbe-camera). Missing and corrupt frames are
// counted and skipped. With loop, the dataset starts again with stamps and sequence numbers that
// keep increasing, so downstream time never goes back. Each camera decodes `read_ahead` frames ahead
// on a thread of its own (DecodeAhead); the vision library runs when a frame is taken (next()).

#include "decode_ahead.hpp"

#include "conbe/dataset/frame_source.hpp"
#include "conbe/vision/camera_frame_processor.hpp"

#include <Features.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace conbe::replay {

struct PlayedFrame {
  std::size_t camera = 0;  // index into cameras()
  conbe::dataset::FrameStatus status = conbe::dataset::FrameStatus::Ok;
  uint64_t seq = 0;
  int64_t stamp_ns = 0;
  conbe_msgs::msg::Features features;  // filled when status is Ok
  std::string problem;                 // file and reason when missing or corrupt
};

class DatasetPlayer {
 public:
  /// Opens every camera of `manifest` named in `cameras` (all when empty). `paced_speed`: the speed
  /// replay paces the frames at (1: real time; 0: not paced, lockstep or step); paced, each camera's
  /// next decode holds off a third of its frame period after a frame is taken (DecodeAhead). Throws
  /// std::runtime_error on an unreadable source, a camera not in the dataset, or an empty dataset.
  DatasetPlayer(const conbe::dataset::Manifest& manifest, const std::vector<std::string>& cameras,
                const conbe::vision::VisionConfig& vision, bool loop,
                int64_t max_pixels = conbe::vision::kDefaultMaxImagePixels,
                conbe::vision::FrameDecode decode = conbe::vision::FrameDecode::Full, std::size_t read_ahead = 0,
                double paced_speed = 0.0);

  /// The stamp of the next frame, nullopt at the end.
  [[nodiscard]] std::optional<int64_t> peek_stamp_ns();
  /// The camera of the next frame (index into cameras()), nullopt at the end.
  [[nodiscard]] std::optional<std::size_t> peek_camera();
  /// The next frame in stamp order (processed by the vision library when Ok); nullopt at the end.
  std::optional<PlayedFrame> next();

  [[nodiscard]] std::size_t camera_count() const { return streams_.size(); }
  [[nodiscard]] const conbe::dataset::CameraStream& camera(std::size_t i) const { return streams_[i].frames->stream(); }
  /// How camera i's frames decode (conbe::dataset::FrameSource::decoding).
  [[nodiscard]] const std::string& decoding(std::size_t i) const { return streams_[i].frames->decoding(); }
  /// The camera frame (BGR) of the last frame next() returned for `camera`, until the next next()
  /// of that camera.
  [[nodiscard]] const cv::Mat& image(std::size_t camera) const { return streams_[camera].image; }
  [[nodiscard]] uint64_t missing() const { return missing_; }
  [[nodiscard]] uint64_t corrupt() const { return corrupt_; }
  [[nodiscard]] uint64_t loops() const { return loops_; }
  /// Continues a stream another replay left at `last_stamp_ns` (the newest stamp it published) with
  /// `last_seq` (camera name -> its last seq): the dataset plays from its start again, as a new pass
  /// of a loop does, its first frame one frame period after `last_stamp_ns` and every camera's seqs
  /// after its last one (a camera not in `last_seq` keeps its own). Call before the first frame.
  void continue_after(int64_t last_stamp_ns, const std::map<std::string, uint64_t>& last_seq);
  /// Frames per pass, all cameras (-1 when a video's length is unknown).
  [[nodiscard]] long frames_per_pass() const { return frames_per_pass_; }

 private:
  struct Stream {
    std::unique_ptr<DecodeAhead> frames;
    std::unique_ptr<conbe::vision::CameraFrameProcessor> processor;
    std::optional<PlayedFrame> pending;  // read ahead, not yet processed
    cv::Mat pending_image;               // its frame
    cv::Mat image;                       // the frame next() returned last
    bool ended = false;
    uint64_t seq_offset = 0;  // loops x frames
    uint64_t frames_seen = 0; // this pass
  };
  void fill(Stream& s, std::size_t index);
  bool restart();
  std::vector<Stream> streams_;
  bool loop_;
  uint64_t missing_ = 0, corrupt_ = 0, loops_ = 0;
  int64_t stamp_offset_ns_ = 0;
  long frames_per_pass_ = 0;
};

}  // namespace conbe::replay
