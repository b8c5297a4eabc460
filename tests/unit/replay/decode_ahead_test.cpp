// Decoding ahead changes when a frame decodes, never which frames come out: every depth of
// DecodeAhead plays a dataset as the inline decode does (the same statuses, seqs, stamps, features and
// pixels, missing and corrupt frames included), over the passes of a loop; and a stopped player
// leaves no thread behind however far ahead it was.
#include "dataset_player.hpp"
#include "decode_ahead.hpp"

#include "conbe/dataset/dataset_writer.hpp"
#include "conbe/dataset/manifest.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

using conbe::dataset::FrameStatus;
using conbe::replay::DatasetPlayer;
using conbe::replay::DecodeAhead;

namespace {

/// A red and a green ball crossing the view, `frames` frames a camera at 30 Hz.
cv::Mat scene(int frame, int camera) {
  cv::Mat bgr(120, 160, CV_8UC3, cv::Scalar(200, 200, 200));
  cv::circle(bgr, {10 + 9 * frame + 20 * camera, 40}, 12, cv::Scalar(30, 30, 220), cv::FILLED);
  cv::circle(bgr, {150 - 7 * frame, 80 - camera * 10}, 10, cv::Scalar(40, 200, 40), cv::FILLED);
  return bgr;
}

std::string write_dataset(const conbe::testing::TempDir& dir, conbe::dataset::FrameFormat format, int frames) {
  const std::string folder = dir.file(format == conbe::dataset::FrameFormat::Avi ? "avi" : "png");
  conbe::dataset::DatasetWriter w(folder, "crossing", format);
  w.add_camera("head", "head_camera", 30, 1'000'000'000, 160, 120);
  w.add_camera("hand", "hand_camera", 30, 1'000'000'000, 160, 120);
  for (int i = 0; i < frames; ++i) {
    w.write("head", scene(i, 0));
    w.write("hand", scene(i, 1));
  }
  w.finish();
  return folder;
}

struct Played {
  std::size_t camera;
  FrameStatus status;
  uint64_t seq;
  int64_t stamp_ns;
  conbe_msgs::msg::Features features;
  std::vector<uint8_t> pixels;
};

std::vector<Played> play(const std::string& folder, std::size_t read_ahead, bool loop, std::size_t limit) {
  DatasetPlayer player(conbe::dataset::load_manifest(folder), {}, {}, loop, conbe::vision::kDefaultMaxImagePixels,
                       conbe::vision::FrameDecode::Full, read_ahead);
  std::vector<Played> out;
  while (out.size() < limit) {
    auto f = player.next();
    if (!f) break;
    Played p{f->camera, f->status, f->seq, f->stamp_ns, f->features, {}};
    if (f->status == FrameStatus::Ok) {
      const cv::Mat& image = player.image(f->camera);
      p.pixels.assign(image.datastart, image.dataend);
    }
    out.push_back(std::move(p));
  }
  return out;
}

void expect_same(const std::vector<Played>& inline_decode, const std::vector<Played>& ahead, std::size_t depth) {
  ASSERT_EQ(inline_decode.size(), ahead.size()) << "depth " << depth;
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    SCOPED_TRACE("depth " + std::to_string(depth) + ", frame " + std::to_string(i));
    EXPECT_EQ(ahead[i].camera, inline_decode[i].camera);
    EXPECT_EQ(ahead[i].status, inline_decode[i].status);
    EXPECT_EQ(ahead[i].seq, inline_decode[i].seq);
    EXPECT_EQ(ahead[i].stamp_ns, inline_decode[i].stamp_ns);
    EXPECT_TRUE(ahead[i].features == inline_decode[i].features);
    EXPECT_TRUE(ahead[i].pixels == inline_decode[i].pixels);
  }
}

}  // namespace

TEST(DecodeAhead, EveryDepthPlaysAVideoDatasetAsTheInlineDecodeOverALoopsPasses) {
  const conbe::testing::TempDir dir;
  const std::string folder = write_dataset(dir, conbe::dataset::FrameFormat::Avi, 12);
  // Two and a half passes of 24 frames: the rewinds happen while frames are decoded ahead.
  const auto inline_decode = play(folder, 0, true, 60);
  ASSERT_EQ(inline_decode.size(), 60u);
  EXPECT_EQ(inline_decode.back().seq, 29u);  // seqs go on across passes
  std::size_t found = 0;
  for (const auto& p : inline_decode) found += p.features.red().present() + p.features.green().present();
  EXPECT_GT(found, 0u) << "the scene must give the vision something to find";
  for (std::size_t depth : {1, 2, 8}) expect_same(inline_decode, play(folder, depth, true, 60), depth);
}

TEST(DecodeAhead, MissingAndCorruptFramesComeOutWhereTheyAre) {
  const conbe::testing::TempDir dir;
  const std::string folder = write_dataset(dir, conbe::dataset::FrameFormat::Png, 8);
  const auto manifest = conbe::dataset::load_manifest(folder);
  // One frame gone, one that does not decode (the pattern of the bundled writer: head/%05d.png).
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(folder))
    if (e.path().extension() == ".png") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 16u);
  std::filesystem::remove(files[3]);
  std::ofstream(files[10], std::ios::trunc) << "not a png";

  const auto inline_decode = play(folder, 0, false, 100);
  std::size_t missing = 0, corrupt = 0;
  for (const auto& p : inline_decode) {
    missing += p.status == FrameStatus::Missing;
    corrupt += p.status == FrameStatus::Corrupt;
  }
  EXPECT_EQ(missing, 1u);
  EXPECT_EQ(corrupt, 1u);
  for (std::size_t depth : {1, 3}) expect_same(inline_decode, play(folder, depth, false, 100), depth);
}

TEST(DecodeAhead, TakesInOrderRewindsAndStopsWhileFramesWaitUntaken) {
  const conbe::testing::TempDir dir;
  const std::string folder = write_dataset(dir, conbe::dataset::FrameFormat::Avi, 6);
  const auto manifest = conbe::dataset::load_manifest(folder);
  DecodeAhead ahead(std::make_unique<conbe::dataset::FrameSource>(manifest, manifest.cameras[0]), 4);
  for (uint64_t seq = 0; seq < 6; ++seq) {
    auto f = ahead.take();
    ASSERT_EQ(f.status, FrameStatus::Ok);
    EXPECT_EQ(f.seq, seq);
    ahead.recycle(std::move(f.bgr));
  }
  EXPECT_EQ(ahead.take().status, FrameStatus::End);
  EXPECT_EQ(ahead.take().status, FrameStatus::End);  // until a rewind
  ahead.rewind();
  EXPECT_EQ(ahead.take().seq, 0u);
  EXPECT_EQ(ahead.take().seq, 1u);
  ahead.rewind();  // frames 2.. were decoded ahead: dropped
  EXPECT_EQ(ahead.take().seq, 0u);
  // The destructor stops the thread with frames decoded and not taken.
}

TEST(DecodeAhead, HoldsTheNextDecodeAfterATakeWhileADecodedFrameIsStillInHand) {
  using namespace std::chrono_literals;
  const conbe::testing::TempDir dir;
  const std::string folder = write_dataset(dir, conbe::dataset::FrameFormat::Avi, 6);
  const auto manifest = conbe::dataset::load_manifest(folder);
  DecodeAhead ahead(std::make_unique<conbe::dataset::FrameSource>(manifest, manifest.cameras[0]), 2, 1h);
  const auto ready = [&ahead](std::size_t n) {
    return conbe::testing::wait_until([&] { return ahead.frames_ready() == n; }, 20s);
  };
  ASSERT_TRUE(ready(2));  // nothing taken yet: no hold
  EXPECT_EQ(ahead.take().seq, 0u);
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(ahead.frames_ready(), 1u) << "frame 2 was decoded while frame 1 was still in hand";
  EXPECT_EQ(ahead.take().seq, 1u);  // none left in hand: the hold is lifted
  ASSERT_TRUE(ready(2)) << "the decode did not go on once no decoded frame was left";
  EXPECT_EQ(ahead.take().seq, 2u);
  EXPECT_EQ(ahead.take().seq, 3u);
  // The destructor ends the thread in the middle of an hour's hold.
}

TEST(DecodeAhead, ASourceThatCannotOpenAgainAtARewindIsReported) {
  const conbe::testing::TempDir dir;
  const std::string folder = write_dataset(dir, conbe::dataset::FrameFormat::Avi, 3);
  const auto manifest = conbe::dataset::load_manifest(folder);
  for (std::size_t depth : {0, 2}) {
    DecodeAhead ahead(std::make_unique<conbe::dataset::FrameSource>(manifest, manifest.cameras[0]), depth);
    while (ahead.take().status != FrameStatus::End) {
    }
    const std::string video = manifest.path_of(manifest.cameras[0].source);
    const std::string moved = video + ".away";
    std::filesystem::rename(video, moved);
    try {
      // Inline (depth 0) the rewind itself opens the file and throws; ahead, the next take().
      ahead.rewind();
      (void)ahead.take();
      ADD_FAILURE() << "depth " << depth << ": a rewind onto a missing video gave a frame";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
    }
    std::filesystem::rename(moved, video);
  }  // and each destructor ends its thread (no retrying the rewind for ever)
}
