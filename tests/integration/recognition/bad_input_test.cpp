// Bad input: missing and corrupt frames are counted, skipped and reported on diagnostics; an
// unreadable video, an empty dataset and a malformed manifest give clear errors and a non-zero exit.

#include "conbe/dataset/generator.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "recorder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace std::chrono_literals;

namespace {

std::string make_png_dataset(const conbe::testing::TempDir& dir, double seconds) {
  conbe::dataset::ScenarioOptions o;
  o.duration_s = seconds;
  o.noise_sigma = 0.0;  // small PNGs
  const std::string ds = dir.file("png");
  conbe::dataset::generate_dataset(o, ds, "png", conbe::dataset::FrameFormat::Png);
  return ds;
}

struct Result {
  int code;
  std::string output;
};

Result replay(const std::vector<std::string>& args) {
  std::vector<std::string> argv{conbe::testing::bin("conbe-replay"), "terminal_topics:=[]", "wait_for_graph:=false"};
  argv.insert(argv.end(), args.begin(), args.end());
  conbe::testing::Process p(argv);
  const auto code = p.wait(60s);
  return {code.value_or(-1), p.output()};
}

TEST(ReplayBadInput, MissingAndCorruptFramesAreCountedSkippedAndReported) {
  conbe::testing::TempDir dir;
  const auto ds = make_png_dataset(dir, 2.5);
  std::filesystem::remove(ds + "/hand/00005.png");
  std::ofstream(ds + "/hand/00007.png") << "garbage";
  std::ofstream(ds + "/head/00009.png") << "\x89PNG broken";
  conbe::testing::PipelineRecorder recorder;
  conbe::testing::Process p({conbe::testing::bin("conbe-replay"), "dataset:=" + ds, "terminal_topics:=[]",
                             "wait_for_graph:=false", "mode:=realtime"});
  ASSERT_EQ(p.wait(60s), 0) << p.output();
  const auto out = p.output();
  EXPECT_NE(out.find("frame 5 missing"), std::string::npos) << out;
  EXPECT_NE(out.find("frame 7 corrupt"), std::string::npos) << out;
  EXPECT_NE(out.find("frame 9 corrupt"), std::string::npos) << out;
  EXPECT_NE(out.find("1 missing, 2 corrupt"), std::string::npos) << out;
  // Diagnostics: the counts and a WARN status.
  bool reported = false;
  for (const auto& array : recorder.diagnostics())
    for (const auto& status : array.status()) {
      if (status.name().find("replay") == std::string::npos) continue;
      bool missing = false, corrupt = false;
      for (const auto& kv : status.values()) {
        if (kv.key() == "missing_frames" && std::stod(kv.value()) == 1.0) missing = true;
        if (kv.key() == "corrupt_frames" && std::stod(kv.value()) == 2.0) corrupt = true;
      }
      if (missing && corrupt && status.level() == 1) reported = true;
    }
  EXPECT_TRUE(reported) << "no diagnostics with missing_frames=1, corrupt_frames=2 and WARN";
}

TEST(ReplayBadInput, UnreadableVideoExitsNonZero) {
  conbe::testing::TempDir dir;
  dir.write("hand.avi", std::string(10000, '\x42'));
  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras:\n  - {name: hand, rate_hz: 30, source: hand.avi}\n");
  const auto r = replay({"dataset:=" + dir.path()});
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot open video"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("hand.avi"), std::string::npos) << r.output;
}

TEST(ReplayBadInput, EmptyDatasetsExitNonZero) {
  conbe::testing::TempDir dir;
  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras: []\n");
  auto r = replay({"dataset:=" + dir.path()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("empty dataset"), std::string::npos) << r.output;

  std::filesystem::create_directories(dir.file("hand"));
  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras:\n  - {name: hand, rate_hz: 30, frames: 0, source: hand/%05d.png}\n");
  r = replay({"dataset:=" + dir.path()});
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("empty: no frames"), std::string::npos) << r.output;
}

TEST(ReplayBadInput, ADatasetWhoseFramesAreAllCorruptExitsNonZero) {
  // Issue 13: it exited 0; docs/dataset.md calls a dataset with no frame an error. The per-frame
  // warnings are rate-limited (a line per camera and kind per second, with a count).
  conbe::testing::TempDir dir;
  const auto ds = make_png_dataset(dir, 1.0);
  int frames = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(ds))
    if (e.path().extension() == ".png") {
      std::ofstream(e.path()) << "garbage";
      ++frames;
    }
  ASSERT_GT(frames, 20);
  const auto rt = replay({"dataset:=" + ds, "mode:=realtime"});
  EXPECT_EQ(rt.code, 1) << rt.output;
  EXPECT_NE(rt.output.find("none of its frames could be played (0 missing, " + std::to_string(frames) + " corrupt)"),
            std::string::npos)
      << rt.output;
  EXPECT_NE(rt.output.find(ds), std::string::npos) << rt.output;
  EXPECT_LT(std::count(rt.output.begin(), rt.output.end(), '\n'), frames) << rt.output;
}

TEST(ReplayBadInput, MalformedManifestNamesFileLineAndKey) {
  conbe::testing::TempDir dir;
  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras:\n  - name: hand\n    rate_hz: [30\n");
  auto r = replay({"dataset:=" + dir.path()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("manifest.yaml:"), std::string::npos) << r.output;

  dir.write("manifest.yaml", "format: conbe-dataset/1\ncameras:\n  - name: hand\n    rate_hz: -3\n    source: x.avi\n");
  r = replay({"dataset:=" + dir.path()});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("manifest.yaml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rate_hz"), std::string::npos) << r.output;

  r = replay({"dataset:=" + dir.file("nowhere")});
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("no such dataset"), std::string::npos) << r.output;

  r = replay({});
  EXPECT_EQ(r.code, 2) << r.output;  // dataset is required
}

TEST(ReplayBadInput, LockstepWithoutPipelineFails) {
  conbe::testing::TempDir dir;
  const auto ds = make_png_dataset(dir, 0.2);
  conbe::testing::Process p({conbe::testing::bin("conbe-replay"), "dataset:=" + ds, "mode:=lockstep", "wait_timeout_s:=1"});
  EXPECT_EQ(p.wait(30s), 1) << p.output();
  EXPECT_NE(p.output().find("not connected"), std::string::npos) << p.output();
}

TEST(VisionTool, JsonLinesAnnotationsAndUnreadableImages) {
  conbe::testing::TempDir dir;
  const auto ds = make_png_dataset(dir, 4.0 / 30.0);
  conbe::testing::Process p({conbe::testing::bin("conbe-vision"), "--annotate", dir.file("ann"), ds + "/hand/00003.png",
                             ds + "/head/00000.png", dir.file("nothing.png")});
  EXPECT_EQ(p.wait(30s), 1) << p.output();  // one unreadable image
  const auto out = p.output();
  EXPECT_NE(out.find("\"image\":\"" + ds + "/hand/00003.png\""), std::string::npos) << out;
  EXPECT_NE(out.find("\"flesh\":{"), std::string::npos) << out;
  EXPECT_NE(out.find("cannot read image"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir.file("ann") + "/00003.png"));
}

TEST(CameraComponent, PublishesFeaturesFromAFileAndRecordsADataset) {
  conbe::testing::TempDir dir;
  conbe::dataset::ScenarioOptions o;
  o.duration_s = 1.0;
  conbe::dataset::generate_dataset(o, dir.file("src"), "src", conbe::dataset::FrameFormat::Avi);
  conbe::testing::PipelineRecorder recorder;
  conbe::testing::Process dopamine({conbe::testing::bin("conbe-dopamine")});
  ASSERT_TRUE(recorder.wait_for_publishers({"rt/conbe/dopamine"}, 20s));
  conbe::testing::Process camera({conbe::testing::bin("conbe-camera"), "camera:=hand", "device:=" + dir.file("src") + "/hand.avi",
                                  "rate_hz:=15", "record_dir:=" + dir.file("rec"), "publish_image:=true"});
  EXPECT_EQ(camera.wait(60s), 0) << camera.output();
  std::this_thread::sleep_for(500ms);
  const auto d = recorder.dopamine();
  EXPECT_GE(d.size(), 5u) << camera.output();  // the first frames may go before discovery completes
  if (!d.empty()) {
    EXPECT_EQ(d.back().frame().header().frame_id(), "hand_camera");
  }
  std::ifstream manifest(dir.file("rec") + "/manifest.yaml");
  std::stringstream text;
  text << manifest.rdbuf();
  EXPECT_NE(text.str().find("frames: 30"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("source: hand.avi"), std::string::npos) << text.str();
  // What the camera recorded replays.
  const auto r = replay({"dataset:=" + dir.file("rec"), "mode:=lockstep", "terminal_topics:=[dopamine]", "wait_for_graph:=true"});
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("done: 30 frames published, 0 missing, 0 corrupt"), std::string::npos) << r.output;
}

}  // namespace
