// FfmpegVideo (the dataset's video reader, FFmpeg without OpenCV's videoio) gives the frames
// cv::VideoCapture gives for the same file, pixel for pixel, in an MJPEG and an MPEG-4 Part 2 video
// written as conbe-dataset writes them (cv::VideoWriter); its packets are the file's own; a damaged
// frame does not decode and the next ones keep their places (and a dataset's FrameSource calls it
// corrupt); a file that is no video is refused naming it.

#include "conbe/dataset/ffmpeg_video.hpp"
#include "conbe/dataset/frame_source.hpp"
#include "conbe/dataset/manifest.hpp"
#include "conbe/dataset/scene_renderer.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace {

using conbe::dataset::FfmpegVideo;
using conbe::dataset::VideoRead;

constexpr int kFrames = 24;

/// A video of the generator's hand camera with noise, so that every frame differs.
std::string write_video(const conbe::testing::TempDir& dir, const std::string& name, int fourcc, cv::Size size = {640, 480}) {
  const std::string path = dir.file(name);
  cv::VideoWriter writer(path, fourcc, 30.0, size, true);
  EXPECT_TRUE(writer.isOpened()) << path;
  conbe::dataset::ScenarioOptions scenario;
  scenario.noise_sigma = 6.0;
  cv::Mat frame;
  for (int i = 0; i < kFrames; ++i) {
    cv::resize(conbe::dataset::render_frame(scenario, "hand", static_cast<uint64_t>(i * 7)).bgr, frame, size);
    writer.write(frame);
  }
  return path;
}

struct VideoKind {
  std::string fourcc;
  cv::Size size;
};

/// 640x480: the conversion writes into the frame itself; 100x76 (rows of 300 bytes, not a multiple
/// of 32): into a buffer of FFmpeg's, then copied.
class FfmpegVideoAsVideoCapture : public ::testing::TestWithParam<VideoKind> {};

TEST_P(FfmpegVideoAsVideoCapture, EveryFrameHasTheSamePixels) {
  const conbe::testing::TempDir dir;
  const auto [codec, size] = GetParam();
  const std::string path = write_video(dir, "video.avi", cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), size);

  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  FfmpegVideo video(path);
  EXPECT_EQ(video.width_px(), size.width);
  EXPECT_EQ(video.height_px(), size.height);
  EXPECT_EQ(video.codec_name(), codec == "MJPG" ? "mjpeg" : "mpeg4");

  int frames = 0;
  cv::Mat expected, got;
  for (;;) {
    const bool more = capture.read(expected);
    const VideoRead read = video.next_frame(got);
    ASSERT_EQ(read == VideoRead::Frame, more) << "frame " << frames;
    if (!more) break;
    ASSERT_EQ(got.type(), CV_8UC3);
    ASSERT_EQ(got.size(), expected.size()) << "frame " << frames;
    ASSERT_EQ(cv::norm(got, expected, cv::NORM_INF), 0.0) << "frame " << frames << " differs from cv::VideoCapture's";
    ++frames;
  }
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(video.next_frame(got), VideoRead::End) << "the end stays the end";
}

INSTANTIATE_TEST_SUITE_P(Codecs, FfmpegVideoAsVideoCapture,
                         ::testing::Values(VideoKind{"MJPG", {640, 480}}, VideoKind{"mp4v", {640, 480}},
                                           VideoKind{"MJPG", {100, 76}}, VideoKind{"mp4v", {100, 76}}));

TEST(FfmpegVideo, PacketsAreTheFilesOwnJpegsAsVideoCaptureGivesThemRaw) {
  const conbe::testing::TempDir dir;
  const std::string path = write_video(dir, "video.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  cv::VideoCapture capture(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.set(cv::CAP_PROP_FORMAT, -1));
  FfmpegVideo video(path);
  std::vector<uint8_t> packet;
  cv::Mat raw;
  int packets = 0;
  while (capture.read(raw)) {
    ASSERT_EQ(video.next_packet(packet), VideoRead::Frame) << "packet " << packets;
    ASSERT_EQ(packet.size(), raw.total()) << "packet " << packets;
    EXPECT_TRUE(std::equal(packet.begin(), packet.end(), raw.ptr<uint8_t>())) << "packet " << packets;
    ASSERT_GE(packet.size(), 2u);
    EXPECT_EQ(packet[0], 0xFF);  // a JPEG's start of image
    EXPECT_EQ(packet[1], 0xD8);
    ++packets;
  }
  EXPECT_EQ(packets, kFrames);
  EXPECT_EQ(video.next_packet(packet), VideoRead::End);
}

TEST(FfmpegVideo, AFileThatIsNoVideoIsRefusedNamingIt) {
  const conbe::testing::TempDir dir;
  const std::string path = dir.file("notes.avi");
  std::ofstream(path) << "not a video at all\n";
  try {
    FfmpegVideo video(path);
    FAIL() << "opened " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(FfmpegVideo, ADamagedFrameDoesNotDecodeAndTheNextOnesComeInTheirPlace) {
  const conbe::testing::TempDir dir;
  const std::string path = write_video(dir, "video.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  std::vector<cv::Mat> intact;
  {
    FfmpegVideo video(path);
    cv::Mat frame;
    while (video.next_frame(frame) == VideoRead::Frame) intact.push_back(frame.clone());
  }
  ASSERT_EQ(intact.size(), static_cast<size_t>(kFrames));
  // Frame 5's JPEG: everything after its start-of-image marker zeroed (no marker, no scan data).
  std::vector<char> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::string soi = "\xFF\xD8\xFF";
  size_t at = 0;
  for (int i = 0; i <= 5; ++i) at = std::search(bytes.begin() + static_cast<long>(at) + (i ? 1 : 0), bytes.end(), soi.begin(), soi.end()) - bytes.begin();
  const size_t next = std::search(bytes.begin() + static_cast<long>(at) + 1, bytes.end(), soi.begin(), soi.end()) - bytes.begin();
  ASSERT_LT(next, bytes.size());
  std::fill(bytes.begin() + static_cast<long>(at) + 2, bytes.begin() + static_cast<long>(next) - 64, '\0');
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));

  FfmpegVideo video(path);
  cv::Mat frame;
  for (int i = 0; i < kFrames; ++i) {
    const VideoRead read = video.next_frame(frame);
    if (i == 5) {
      EXPECT_EQ(read, VideoRead::Undecodable) << "the damaged frame";
      continue;
    }
    ASSERT_EQ(read, VideoRead::Frame) << "frame " << i;
    EXPECT_EQ(cv::norm(frame, intact[static_cast<size_t>(i)], cv::NORM_INF), 0.0) << "frame " << i << " is not in its place";
  }
  EXPECT_EQ(video.next_frame(frame), VideoRead::End);

  // The dataset's view of it: frame 5 corrupt, named; the others in their places; then the end.
  std::ofstream(dir.file("manifest.yaml")) << "format: conbe-dataset/1\ncameras:\n"
                                             "  - {name: hand, rate_hz: 30, width: 640, height: 480, frames: "
                                          << kFrames << ", source: video.avi}\n";
  const auto manifest = conbe::dataset::load_manifest(dir.path());
  conbe::dataset::FrameSource source(manifest, manifest.cameras[0]);
  uint64_t seq = 0;
  for (int i = 0; i < kFrames; ++i) {
    const conbe::dataset::FrameStatus status = source.next(frame, seq);
    EXPECT_EQ(seq, static_cast<uint64_t>(i));
    if (i == 5) {
      EXPECT_EQ(status, conbe::dataset::FrameStatus::Corrupt);
      EXPECT_NE(source.last_problem().find("video.avi: frame 5 does not decode"), std::string::npos) << source.last_problem();
      continue;
    }
    ASSERT_EQ(status, conbe::dataset::FrameStatus::Ok) << "frame " << i << ": " << source.last_problem();
    EXPECT_EQ(cv::norm(frame, intact[static_cast<size_t>(i)], cv::NORM_INF), 0.0) << "frame " << i;
  }
  EXPECT_EQ(source.next(frame, seq), conbe::dataset::FrameStatus::End);
}

TEST(FfmpegVideo, ATruncatedVideoEndsWhereItsDataEnds) {
  const conbe::testing::TempDir dir;
  const std::string path = write_video(dir, "video.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
  std::vector<char> bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  FfmpegVideo video(path);
  cv::Mat frame;
  int frames = 0;
  VideoRead read;
  while ((read = video.next_frame(frame)) != VideoRead::End) frames += read == VideoRead::Frame ? 1 : 0;
  EXPECT_GT(frames, 0);
  EXPECT_LT(frames, kFrames);
}

}  // namespace
