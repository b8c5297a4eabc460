#pragma once
// Writes a dataset (docs/dataset.md): frames of each camera as an MJPG .avi or a PNG sequence, the
// manifest, and optionally ground truth. Used by conbe-dataset and by conbe-camera's recorder.

#include "conbe/dataset/ground_truth.hpp"
#include "conbe/dataset/manifest.hpp"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <map>
#include <string>
#include <vector>

namespace conbe::dataset {

enum class FrameFormat { Avi, Png };

class DatasetWriter {
 public:
  /// Creates `folder` (and parents). Throws std::runtime_error if it cannot.
  DatasetWriter(std::string folder, std::string name, FrameFormat format);
  ~DatasetWriter();
  DatasetWriter(const DatasetWriter&) = delete;
  DatasetWriter& operator=(const DatasetWriter&) = delete;

  void set_description(const std::string& text) { manifest_.description = text; }
  /// Declares a camera before its first frame.
  void add_camera(const std::string& name, const std::string& frame_id, double rate_hz, int64_t start_stamp_ns,
                  int width_px, int height_px);
  /// Appends the next frame of `camera`. Throws std::runtime_error when it cannot be written.
  void write(const std::string& camera, const cv::Mat& bgr);
  void add_truth(TruthRow row) { truth_.push_back(std::move(row)); }
  /// Closes the videos and writes the manifest (and truth.csv if any rows). Called by the destructor
  /// if not before.
  void finish();

  [[nodiscard]] const std::string& folder() const { return folder_; }

 private:
  struct Stream {
    std::size_t index = 0;  // in manifest_.cameras
    cv::VideoWriter video;
    long written = 0;
  };
  std::string folder_;
  FrameFormat format_;
  Manifest manifest_;
  std::map<std::string, Stream> streams_;
  std::vector<TruthRow> truth_;
  bool finished_ = false;
};

}  // namespace conbe::dataset
