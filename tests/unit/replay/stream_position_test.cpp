// A restarted replay continues the stream's time (issue 13): the stream position file round-trips,
// is refused clearly when malformed, and DatasetPlayer::continue_after plays the dataset again with
// stamps and seqs after the last ones published, exactly as a loop's next pass does.
#include "dataset_player.hpp"
#include "stream_position.hpp"

#include "conbe/dataset/dataset_writer.hpp"
#include "conbe/dataset/manifest.hpp"
#include "conbe/runtime/config.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <filesystem>

using conbe::replay::DatasetPlayer;
using conbe::replay::StreamPosition;
using ::testing::HasSubstr;

namespace {

/// Two cameras at 30 Hz, 4 frames each, from dataset time 1 s.
std::string tiny_dataset(const conbe::testing::TempDir& dir) {
  const std::string folder = dir.file("tiny");
  conbe::dataset::DatasetWriter w(folder, "tiny", conbe::dataset::FrameFormat::Png);
  w.add_camera("head", "head_camera", 30, 1'000'000'000, 80, 60);
  w.add_camera("hand", "hand_camera", 30, 1'000'000'000, 80, 60);
  const cv::Mat gray(60, 80, CV_8UC3, cv::Scalar(90, 90, 90));
  for (int i = 0; i < 4; ++i) {
    w.write("head", gray);
    w.write("hand", gray);
  }
  w.finish();
  return folder;
}

struct Played {
  std::string camera;
  uint64_t seq;
  int64_t stamp_ns;
};

std::vector<Played> play_all(DatasetPlayer& player) {
  std::vector<Played> out;
  while (auto f = player.next()) out.push_back({player.camera(f->camera).name, f->seq, f->stamp_ns});
  return out;
}

}  // namespace

TEST(StreamPosition, RoundTripsAndAMissingFileIsAFreshStart) {
  const conbe::testing::TempDir dir;
  const std::string path = dir.file("position.yaml");
  EXPECT_FALSE(conbe::replay::read_stream_position(path));
  StreamPosition p;
  p.stamp_ns = 21'000'000'000;
  p.seq = {{"hand", 599}, {"head", 598}};
  ASSERT_TRUE(conbe::replay::write_stream_position(path, p));
  const auto back = conbe::replay::read_stream_position(path);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->stamp_ns, p.stamp_ns);
  EXPECT_EQ(back->seq, p.seq);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(StreamPosition, AMalformedFileNamesFileLineAndKey) {
  const conbe::testing::TempDir dir;
  const std::string path = dir.write("position.yaml", "stamp_ns: 5\nseq: {hand: -1}\n");
  try {
    (void)conbe::replay::read_stream_position(path);
    FAIL() << "accepted";
  } catch (const conbe::rt::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    EXPECT_THAT(e.what(), HasSubstr("seq.hand"));
  }
  const std::string unknown = dir.write("unknown.yaml", "stamp_ns: 5\nseq: {}\nstep: 3\n");
  EXPECT_THROW((void)conbe::replay::read_stream_position(unknown), conbe::rt::ConfigError);
}

TEST(DatasetPlayerContinue, PlaysAgainAfterTheLastStampAndSeqsPublished) {
  const conbe::testing::TempDir dir;
  const auto manifest = conbe::dataset::load_manifest(tiny_dataset(dir));
  DatasetPlayer fresh(manifest, {}, {}, false);
  const auto first = play_all(fresh);
  ASSERT_EQ(first.size(), 8u);
  EXPECT_EQ(first.front().stamp_ns, 1'000'000'000);
  EXPECT_EQ(first.front().seq, 0u);

  // The previous replay was killed after hand 2 (the newest stamp); head had reached 2 as well.
  const int64_t last_ns = 1'000'000'000 + 66'666'667;
  DatasetPlayer resumed(manifest, {}, {}, false);
  resumed.continue_after(last_ns, {{"hand", 2}, {"head", 2}});
  const auto again = play_all(resumed);
  ASSERT_EQ(again.size(), 8u);
  const int64_t period_ns = 33'333'333;
  for (size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].camera, first[i].camera) << i;               // the same frames in the same order
    EXPECT_EQ(again[i].seq, first[i].seq + 3) << i;                 // after each camera's last seq
    EXPECT_EQ(again[i].stamp_ns, first[i].stamp_ns - 1'000'000'000 + last_ns + period_ns) << i;  // one period after
    EXPECT_GT(again[i].stamp_ns, last_ns) << i;
  }
}

TEST(DatasetPlayerContinue, ALoopAfterAContinueKeepsIncreasing) {
  const conbe::testing::TempDir dir;
  const auto manifest = conbe::dataset::load_manifest(tiny_dataset(dir));
  DatasetPlayer player(manifest, {}, {}, true);
  player.continue_after(5'000'000'000, {{"hand", 10}});
  int64_t last_ns = 5'000'000'000;
  uint64_t last_hand = 10;
  for (int i = 0; i < 20; ++i) {  // two and a half passes
    const auto f = player.next();
    ASSERT_TRUE(f);
    EXPECT_GE(f->stamp_ns, last_ns);
    last_ns = f->stamp_ns;
    if (player.camera(f->camera).name == "hand") {
      EXPECT_EQ(f->seq, last_hand + 1);
      last_hand = f->seq;
    }
  }
}
