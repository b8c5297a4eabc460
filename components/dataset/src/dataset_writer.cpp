#include "conbe/dataset/dataset_writer.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace conbe::dataset {

DatasetWriter::DatasetWriter(std::string folder, std::string name, FrameFormat format)
    : folder_(std::move(folder)), format_(format) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw std::runtime_error("cannot create dataset folder '" + folder_ + "': " + ec.message());
  manifest_.name = std::move(name);
  manifest_.folder = folder_;
}

DatasetWriter::~DatasetWriter() {
  try {
    finish();
  } catch (...) {
    // Destructors do not throw; finish() explicitly to see the error.
  }
}

void DatasetWriter::add_camera(const std::string& name, const std::string& frame_id, double rate_hz,
                               int64_t start_stamp_ns, int width_px, int height_px) {
  if (streams_.count(name) != 0) throw std::invalid_argument("camera '" + name + "' added twice");
  CameraStream s;
  s.name = name;
  s.frame_id = frame_id;
  s.rate_hz = rate_hz;
  s.start_stamp_ns = start_stamp_ns;
  s.width_px = width_px;
  s.height_px = height_px;
  s.frames = 0;
  Stream stream;
  stream.index = manifest_.cameras.size();
  if (format_ == FrameFormat::Avi) {
    s.source = name + ".avi";
    const std::string path = (std::filesystem::path(folder_) / s.source).string();
    stream.video.open(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), rate_hz, cv::Size(width_px, height_px), true);
    if (!stream.video.isOpened()) throw std::runtime_error("cannot write video '" + path + "'");
    stream.video.set(cv::VIDEOWRITER_PROP_QUALITY, 95);
  } else {
    s.source = name + "/%05d.png";
    std::filesystem::create_directories(std::filesystem::path(folder_) / name);
  }
  manifest_.cameras.push_back(s);
  streams_.emplace(name, std::move(stream));
}

void DatasetWriter::write(const std::string& camera, const cv::Mat& bgr) {
  auto it = streams_.find(camera);
  if (it == streams_.end()) throw std::invalid_argument("camera '" + camera + "' was not added");
  Stream& s = it->second;
  CameraStream& c = manifest_.cameras[s.index];
  if (bgr.cols != c.width_px || bgr.rows != c.height_px || bgr.type() != CV_8UC3)
    throw std::invalid_argument("camera '" + camera + "': frame size differs from the declared one");
  if (format_ == FrameFormat::Avi) {
    s.video.write(bgr);
  } else {
    char file[32];
    std::snprintf(file, sizeof file, "%05ld.png", s.written);
    const auto path = std::filesystem::path(folder_) / camera / file;
    if (!cv::imwrite(path.string(), bgr, {cv::IMWRITE_PNG_COMPRESSION, 1}))
      throw std::runtime_error("cannot write '" + path.string() + "'");
  }
  ++s.written;
  c.frames = s.written;
}

void DatasetWriter::finish() {
  if (finished_) return;
  finished_ = true;
  for (auto& [name, s] : streams_) s.video.release();
  if (!truth_.empty()) {
    manifest_.ground_truth = "truth.csv";
    write_truth_csv(truth_, (std::filesystem::path(folder_) / manifest_.ground_truth).string());
  }
  save_manifest(manifest_, folder_);
}

}  // namespace conbe::dataset
