// The dataset format and generator: determinism, stamps, manifest errors, missing/corrupt frames,
// unreadable videos, and MJPG round trips against the ground truth, decoded in full or reduced.

#include "conbe/dataset/frame_source.hpp"
#include "conbe/dataset/generator.hpp"
#include "conbe/dataset/scene_renderer.hpp"
#include "conbe/runtime/config.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "conbe/vision/bounded_image.hpp"
#include "conbe/vision/feature_extractor.hpp"
#include "conbe/vision/reduced_decode.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

namespace {

using namespace conbe::dataset;

TEST(Generator, DeterministicInSeed) {
  ScenarioOptions o;
  o.noise_sigma = 5.0;
  const auto a = render_frame(o, "hand", 100), b = render_frame(o, "hand", 100);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  o.seed = 2;
  EXPECT_GT(cv::norm(a.bgr, render_frame(o, "hand", 100).bgr, cv::NORM_INF), 0.0);
}

TEST(Generator, ScenarioPhases) {
  ScenarioOptions o;
  EXPECT_EQ(scene_at(o, 0.0).phase, "search");
  EXPECT_EQ(scene_at(o, 5.0).phase, "approach");
  EXPECT_NEAR(scene_at(o, 2.0).hand_object.distance_cm, 50.0, 1e-9);  // enters at 50 cm
  EXPECT_EQ(scene_at(o, 15.0).phase, "grasped");
  EXPECT_NEAR(scene_at(o, 15.0).hand_object.distance_cm, o.grasp_distance_cm, 1e-9);
  o.condition = 2;
  EXPECT_EQ(scene_at(o, 10.0).phase, "near");
  EXPECT_EQ(scene_at(o, 13.0).phase, "withdraw");
  EXPECT_EQ(scene_at(o, 19.0).phase, "gone");
  EXPECT_FALSE(scene_at(o, 19.0).hand_object.visible);
  o.condition = 3;
  EXPECT_THROW(check(o), std::invalid_argument);
}

TEST(Manifest, StampsAreIntegerNanoseconds) {
  CameraStream s;
  s.rate_hz = 30.0;
  s.start_stamp_ns = 1'000'000'000;
  EXPECT_EQ(s.stamp_ns(0), 1'000'000'000);
  EXPECT_EQ(s.stamp_ns(1), 1'033'333'333);
  EXPECT_EQ(s.stamp_ns(30), 2'000'000'000);
  EXPECT_EQ(s.stamp_ns(30 * 3600), 3601'000'000'000);
}

std::string manifest_error(const std::string& text) {
  conbe::testing::TempDir dir;
  dir.write("manifest.yaml", text);
  try {
    (void)load_manifest(dir.path());
  } catch (const conbe::rt::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Manifest, MalformedManifestsGiveClearErrors) {
  EXPECT_NE(manifest_error("format: conbe-dataset/1\ncameras: [\n").find("manifest.yaml"), std::string::npos);
  EXPECT_NE(manifest_error("cameras: []\n").find("format"), std::string::npos);
  EXPECT_NE(manifest_error("format: other/2\ncameras: []\n").find("conbe-dataset/1"), std::string::npos);
  EXPECT_NE(manifest_error("format: conbe-dataset/1\ncameras: []\n").find("empty dataset"), std::string::npos);
  EXPECT_NE(manifest_error("format: conbe-dataset/1\n").find("cameras"), std::string::npos);
  const auto no_rate = manifest_error("format: conbe-dataset/1\ncameras:\n  - name: hand\n    source: hand.avi\n");
  EXPECT_NE(no_rate.find("rate_hz"), std::string::npos) << no_rate;
  const auto bad_rate = manifest_error("format: conbe-dataset/1\ncameras:\n  - name: hand\n    rate_hz: fast\n    source: h.avi\n");
  EXPECT_NE(bad_rate.find("manifest.yaml:4"), std::string::npos) << bad_rate;
  EXPECT_NE(manifest_error("format: conbe-dataset/1\ncameras:\n  - name: hand\n    rate: 30\n").find("rate"), std::string::npos);
  EXPECT_NE(manifest_error("").find("manifest"), std::string::npos);
  conbe::testing::TempDir none;
  EXPECT_THROW((void)load_manifest(none.path()), conbe::rt::ConfigError);
}

ScenarioOptions short_scenario(int condition, double seconds) {
  ScenarioOptions o;
  o.condition = condition;
  o.duration_s = seconds;
  return o;
}

TEST(FrameSource, MissingAndCorruptFramesAreToldApart) {
  conbe::testing::TempDir dir;
  const std::string ds = dir.file("ds");
  ASSERT_EQ(generate_dataset(short_scenario(1, 6.0 / 30.0), ds, "t", FrameFormat::Png), 6);
  std::filesystem::remove(ds + "/hand/00002.png");
  std::ofstream(ds + "/hand/00003.png") << "not a png";
  const Manifest m = load_manifest(ds);
  ASSERT_EQ(m.cameras.size(), 2u);
  const auto& hand = m.cameras[1];
  ASSERT_EQ(hand.name, "hand");
  EXPECT_EQ(hand.frames, 6);
  FrameSource src(m, hand);
  cv::Mat img;
  uint64_t seq = 0;
  std::vector<FrameStatus> got;
  for (FrameStatus s; (s = src.next(img, seq)) != FrameStatus::End;) got.push_back(s);
  EXPECT_EQ(got, (std::vector<FrameStatus>{FrameStatus::Ok, FrameStatus::Ok, FrameStatus::Missing, FrameStatus::Corrupt,
                                           FrameStatus::Ok, FrameStatus::Ok}));
  src.rewind();
  EXPECT_EQ(src.next(img, seq), FrameStatus::Ok);
  EXPECT_EQ(seq, 0u);
}

/// A PNG of 4x4 pixels whose header announces width x height (a decompression bomb, 1 KB on disk).
std::vector<uchar> png_announcing(uint32_t width, uint32_t height) {
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)), png);
  for (int i = 0; i < 4; ++i) {
    png[16 + i] = static_cast<uchar>(width >> (24 - 8 * i));
    png[20 + i] = static_cast<uchar>(height >> (24 - 8 * i));
  }
  return png;
}

TEST(BoundedImage, SizesComeFromTheHeaderAndAHugeImageIsNotDecoded) {
  conbe::testing::TempDir dir;
  const cv::Mat img(5, 7, CV_8UC3, cv::Scalar(10, 20, 30));
  for (const char* ext : {".png", ".jpg", ".bmp", ".ppm"}) {
    const std::string f = dir.file(std::string("img") + ext);
    ASSERT_TRUE(cv::imwrite(f, img));
    const auto size = conbe::vision::read_image_size(f);
    ASSERT_TRUE(size) << ext;
    EXPECT_EQ(size->width_px, 7) << ext;
    EXPECT_EQ(size->height_px, 5) << ext;
    const auto read = conbe::vision::read_bounded_image(f, 35);
    EXPECT_EQ(read.status, conbe::vision::ImageReadStatus::Ok) << ext;
    EXPECT_EQ(conbe::vision::read_bounded_image(f, 34).status, conbe::vision::ImageReadStatus::TooLarge) << ext;
  }
  const auto bomb = png_announcing(20000, 20000);
  const std::string f = dir.file("bomb.png");
  std::ofstream(f, std::ios::binary).write(reinterpret_cast<const char*>(bomb.data()), static_cast<std::streamsize>(bomb.size()));
  const auto read = conbe::vision::read_bounded_image(f);
  EXPECT_EQ(read.status, conbe::vision::ImageReadStatus::TooLarge);
  EXPECT_TRUE(read.bgr.empty());
  EXPECT_NE(read.problem.find("20000x20000 pixels, above the limit of 16777216"), std::string::npos) << read.problem;
}

TEST(FrameSource, AFrameAboveThePixelLimitIsCorruptAndNamesTheFile) {
  conbe::testing::TempDir dir;
  const std::string ds = dir.file("ds");
  ASSERT_EQ(generate_dataset(short_scenario(1, 4.0 / 30.0), ds, "t", FrameFormat::Png), 4);
  const auto bomb = png_announcing(20000, 20000);
  std::ofstream(ds + "/hand/00001.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(bomb.data()), static_cast<std::streamsize>(bomb.size()));
  const Manifest m = load_manifest(ds);
  FrameSource src(m, m.cameras[1]);
  cv::Mat img;
  uint64_t seq = 0;
  EXPECT_EQ(src.next(img, seq), FrameStatus::Ok);
  EXPECT_EQ(src.next(img, seq), FrameStatus::Corrupt);
  EXPECT_NE(src.last_problem().find("hand/00001.png: 20000x20000 pixels, above the limit"), std::string::npos)
      << src.last_problem();
  EXPECT_EQ(src.next(img, seq), FrameStatus::Ok);
  EXPECT_TRUE(src.last_problem().empty());
}

TEST(FrameSource, UnreadableVideoIsAClearError) {
  conbe::testing::TempDir dir;
  dir.write("hand.avi", std::string(4096, 'x'));
  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras:\n  - {name: hand, rate_hz: 30, source: hand.avi}\n");
  const Manifest m = load_manifest(dir.path());
  try {
    FrameSource src(m, m.cameras[0]);
    FAIL() << "opened a garbage video";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("hand.avi"), std::string::npos) << e.what();
  }
  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras:\n  - {name: hand, rate_hz: 30, source: gone.avi}\n");
  const Manifest m2 = load_manifest(dir.path());
  EXPECT_THROW(FrameSource(m2, m2.cameras[0]), std::runtime_error);
}

TEST(FrameSource, MjpgRoundTripKeepsTheTruth) {
  conbe::testing::TempDir dir;
  const std::string ds = dir.file("ds");
  const auto o = short_scenario(1, 3.0);
  ASSERT_EQ(generate_dataset(o, ds, "t", FrameFormat::Avi), 90);
  const Manifest m = load_manifest(ds);
  const auto truth = read_truth_csv(m.path_of(m.ground_truth));
  ASSERT_EQ(truth.size(), 180u);
  FrameSource src(m, m.cameras[1]);
  conbe::vision::FeatureExtractor fx;
  cv::Mat img;
  uint64_t seq = 0;
  int frames = 0;
  while (src.next(img, seq) == FrameStatus::Ok) {
    const auto f = fx.process(img);
    const auto& t = truth[2 * seq + 1];
    ASSERT_EQ(t.camera, "hand");
    ASSERT_EQ(t.seq, seq);
    EXPECT_NEAR(f.of(conbe::ColorClass::Green).ratio, t.classes[2].ratio, 0.02) << seq;
    ++frames;
  }
  EXPECT_EQ(frames, 90);
}

using conbe::vision::FrameDecode;
using conbe::vision::ImageSize;

TEST(ReducedDecode, TheSmallestScaleThatIsStillTheWorkingSize) {
  using conbe::vision::jpeg_scale_denominator;
  EXPECT_EQ(jpeg_scale_denominator({640, 480}, {80, 60}), 8);
  EXPECT_EQ(jpeg_scale_denominator({640, 480}, {81, 60}), 4);
  EXPECT_EQ(jpeg_scale_denominator({640, 480}, {80, 61}), 4);
  EXPECT_EQ(jpeg_scale_denominator({320, 240}, {80, 60}), 4);
  EXPECT_EQ(jpeg_scale_denominator({159, 119}, {80, 60}), 2);  // 80x60, rounded up
  EXPECT_EQ(jpeg_scale_denominator({158, 118}, {80, 60}), 1);
  EXPECT_EQ(jpeg_scale_denominator({160, 120}, {80, 60}), 2);
  const ImageSize odd = conbe::vision::scaled_size({641, 479}, 8);  // libjpeg rounds up
  EXPECT_EQ(odd.width_px, 81);
  EXPECT_EQ(odd.height_px, 60);
  EXPECT_THROW((void)conbe::vision::color_decode_flag(3), std::invalid_argument);
  EXPECT_EQ(conbe::vision::parse_frame_decode("reduced"), FrameDecode::Reduced);
  EXPECT_EQ(conbe::vision::parse_frame_decode("full"), FrameDecode::Full);
  EXPECT_FALSE(conbe::vision::parse_frame_decode("fast"));
}

TEST(BoundedImage, AJpegDecodesReducedToTheWorkingSizeAndAPngInFull) {
  conbe::testing::TempDir dir;
  cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10, 200, 30));
  cv::rectangle(img, cv::Rect(0, 0, 32, 48), cv::Scalar(250, 20, 20), cv::FILLED);
  for (const char* ext : {".jpg", ".png"}) ASSERT_TRUE(cv::imwrite(dir.file(std::string("img") + ext), img));
  const auto jpg = conbe::vision::read_bounded_image(dir.file("img.jpg"), 64 * 48, ImageSize{8, 6});
  ASSERT_EQ(jpg.status, conbe::vision::ImageReadStatus::Ok) << jpg.problem;
  EXPECT_EQ(jpg.scale_denominator, 8);
  EXPECT_EQ(jpg.bgr.size(), cv::Size(8, 6));
  // Each pixel of the 1/8 decode is its 8x8 block: the left half blue, the right half green.
  EXPECT_GT(jpg.bgr.at<cv::Vec3b>(3, 1)[0], 200);
  EXPECT_GT(jpg.bgr.at<cv::Vec3b>(3, 6)[1], 170);
  const auto png = conbe::vision::read_bounded_image(dir.file("img.png"), 64 * 48, ImageSize{8, 6});
  ASSERT_EQ(png.status, conbe::vision::ImageReadStatus::Ok) << png.problem;
  EXPECT_EQ(png.scale_denominator, 1);
  EXPECT_EQ(png.bgr.size(), cv::Size(64, 48));
  // The pixel limit is the file's, not the reduced image's.
  EXPECT_EQ(conbe::vision::read_bounded_image(dir.file("img.jpg"), 64 * 48 - 1, ImageSize{8, 6}).status,
            conbe::vision::ImageReadStatus::TooLarge);
}

TEST(FrameSource, AReducedDecodeOfAnMjpegVideoIsTheWorkingSizeAndKeepsTheTruth) {
  conbe::testing::TempDir dir;
  const std::string ds = dir.file("ds");
  ASSERT_EQ(generate_dataset(short_scenario(1, 3.0), ds, "t", FrameFormat::Avi), 90);
  const Manifest m = load_manifest(ds);
  const auto truth = read_truth_csv(m.path_of(m.ground_truth));
  FrameSource src(m, m.cameras[1], conbe::vision::kDefaultMaxImagePixels, FrameDecode::Reduced, {80, 60});
  EXPECT_EQ(src.decoding(), "at 1/8 (MJPEG)");
  conbe::vision::FeatureExtractor fx;
  cv::Mat img;
  uint64_t seq = 0;
  int frames = 0;
  while (src.next(img, seq) == FrameStatus::Ok) {
    ASSERT_EQ(img.size(), cv::Size(80, 60)) << seq;
    const auto f = fx.process(img);
    EXPECT_NEAR(f.of(conbe::ColorClass::Green).ratio, truth[2 * seq + 1].classes[2].ratio, 0.02) << seq;
    ++frames;
  }
  EXPECT_EQ(frames, 90);
  src.rewind();  // the raw packets again after a rewind (a loop)
  ASSERT_EQ(src.next(img, seq), FrameStatus::Ok);
  EXPECT_EQ(seq, 0u);
  EXPECT_EQ(img.size(), cv::Size(80, 60));
  // A working size above half the frame's: nothing to gain, decoded in full.
  FrameSource whole(m, m.cameras[1], conbe::vision::kDefaultMaxImagePixels, FrameDecode::Reduced, {321, 240});
  EXPECT_EQ(whole.next(img, seq), FrameStatus::Ok);
  EXPECT_EQ(img.size(), cv::Size(640, 480));
  EXPECT_NE(whole.decoding().find("in full"), std::string::npos) << whole.decoding();
}

TEST(FrameSource, AReducedDecodeOfAPngSequenceIsInFull) {
  conbe::testing::TempDir dir;
  const std::string ds = dir.file("ds");
  ASSERT_EQ(generate_dataset(short_scenario(1, 2.0 / 30.0), ds, "t", FrameFormat::Png), 2);
  const Manifest m = load_manifest(ds);
  FrameSource src(m, m.cameras[1], conbe::vision::kDefaultMaxImagePixels, FrameDecode::Reduced, {80, 60});
  cv::Mat img;
  uint64_t seq = 0;
  ASSERT_EQ(src.next(img, seq), FrameStatus::Ok) << src.last_problem();
  EXPECT_EQ(img.size(), cv::Size(640, 480));
}

}  // namespace
