// conbe-eyes as a real process under Xvfb: its windows open, a screenshot of the X screen (xwd, a
// Debian tool, converted by netpbm's xwdtopnm) shows the eyes (white sclera, the neutral iris), and
// an emotion published over DDS changes the iris colour on screen; eyes/image carries both eyes.
// Needs Xvfb, xwd (x11-apps) and xwdtopnm (netpbm), which bringup/install-deps installs: without them
// the window test fails (a skip would hide a missing install step); the others need no X server.
#include "conbe/runtime/time.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "test_node.hpp"

#include <Emotion.h>
#include <Image.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

namespace {

const std::string kConfig = std::string(CONBE_SOURCE_DIR) + "/bringup/config/eyes.yaml";

struct Rgb {
  int w = 0, h = 0;
  std::vector<unsigned char> data;
  // Pixels within `tol` of (r, g, b).
  [[nodiscard]] int count(int r, int g, int b, int tol) const {
    int n = 0;
    for (std::size_t i = 0; i + 2 < data.size(); i += 3) {
      if (std::abs(data[i] - r) <= tol && std::abs(data[i + 1] - g) <= tol && std::abs(data[i + 2] - b) <= tol) ++n;
    }
    return n;
  }
};

std::string next_token(std::istream& in) {
  std::string tok;
  while (in >> tok) {
    if (tok[0] == '#') {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    return tok;
  }
  return {};
}

std::optional<Rgb> read_ppm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (next_token(in) != "P6") return std::nullopt;
  Rgb img;
  img.w = std::stoi(next_token(in));
  img.h = std::stoi(next_token(in));
  const int maxval = std::stoi(next_token(in));  // xwdtopnm writes 255 or 65535 (2 bytes, big-endian)
  if (maxval != 255 && maxval != 65535) return std::nullopt;
  in.get();
  const std::size_t bytes = maxval == 255 ? 1 : 2;
  std::vector<unsigned char> raw(static_cast<std::size_t>(img.w) * img.h * 3 * bytes);
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
  if (!in) return std::nullopt;
  img.data.resize(raw.size() / bytes);
  for (std::size_t i = 0; i < img.data.size(); ++i) img.data[i] = raw[i * bytes];  // the high byte
  return img;
}

bool have(const std::string& tool) { return std::filesystem::exists(tool); }

std::optional<Rgb> screenshot(const std::string& display, const conbe::testing::TempDir& dir) {
  const std::string xwd = dir.file("screen.xwd");
  const std::string ppm = dir.file("screen.ppm");
  const std::string cmd = "/usr/bin/xwd -root -silent -display " + display + " -out " + xwd +
                          " && /usr/bin/xwdtopnm " + xwd + " > " + ppm + " 2>/dev/null";
  if (const int rc = std::system(cmd.c_str()); rc != 0) {
    ADD_FAILURE() << cmd << ": exit " << rc;
    return std::nullopt;
  }
  auto img = read_ppm(ppm);
  if (!img) ADD_FAILURE() << ppm << ": not a P6 PPM";
  return img;
}

struct Eyes : ::testing::Test {
  void SetUp() override { setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1); }
};

}  // namespace

TEST_F(Eyes, WindowsOpenUnderXvfbAndAScreenshotShowsTheEyes) {
  ASSERT_TRUE(have("/usr/bin/Xvfb") && have("/usr/bin/xwd") && have("/usr/bin/xwdtopnm"))
      << "needs Xvfb (xvfb), xwd (x11-apps) and xwdtopnm (netpbm): ./bringup/install-deps installs them";
  conbe::testing::TempDir dir;
  const std::string display = ":" + std::to_string(100 + getpid() % 800);
  Process xvfb({"/usr/bin/Xvfb", display, "-screen", "0", "640x300x24", "-nolisten", "tcp"});
  bool up = false;
  for (int i = 0; i < 100 && !up; ++i) {
    std::this_thread::sleep_for(100ms);
    up = std::system(("/usr/bin/xwd -root -silent -display " + display + " -out /dev/null 2>/dev/null").c_str()) == 0;
  }
  ASSERT_TRUE(up) << xvfb.output();

  Process eyes({bin("conbe-eyes"), "--params", kConfig, "display:=true", "blink_period_s:=0"},
               {{"DISPLAY", display}, {"QT_QPA_PLATFORM", "xcb"}});
  ASSERT_TRUE(eyes.wait_for_output("window 'conbe_eye_left' open", 30s)) << eyes.output();
  ASSERT_TRUE(eyes.wait_for_output("window 'conbe_eye_right' open", 5s)) << eyes.output();

  // Neutral: white sclera and the grey-blue iris (BGR 160, 120, 70 = RGB 70, 120, 160) on screen.
  std::optional<Rgb> shot;
  for (int i = 0; i < 50; ++i) {
    std::this_thread::sleep_for(200ms);
    shot = screenshot(display, dir);
    if (shot && shot->count(70, 120, 160, 6) > 2000) break;
  }
  ASSERT_TRUE(shot) << "no screenshot";
  EXPECT_EQ(shot->w, 640);
  EXPECT_GT(shot->count(245, 245, 245, 6), 4000) << "sclera";
  EXPECT_GT(shot->count(70, 120, 160, 6), 2000) << "neutral iris";
  EXPECT_LT(shot->count(255, 165, 0, 6), 100);
  std::filesystem::copy_file(dir.file("screen.ppm"), std::string(CONBE_BUILD_DIR) + "/eyes_neutral_screenshot.ppm",
                             std::filesystem::copy_options::overwrite_existing);

  // Happiness over DDS: the amber iris (BGR 0, 165, 255 = RGB 255, 165, 0) appears on screen.
  conbe::testing::TestNode t("eyes_feeder");
  std::vector<sensor_msgs::msg::Image> images;
  t.collect<sensor_msgs::msg::Image>("eyes/image", conbe::rt::Qos::Sensor, images);
  auto emotion = t.node().publisher<conbe_msgs::msg::EmotionState>("emotion", conbe::rt::Qos::State);
  t.start();
  conbe_msgs::msg::EmotionState e;
  e.frame().header().stamp(conbe::rt::time_from_seconds(3.0));
  e.expressed(2);
  e.probabilities()[2] = 1.0;
  emotion.publish(e);
  bool happy = false;
  for (int i = 0; i < 100 && !happy; ++i) {
    std::this_thread::sleep_for(200ms);
    shot = screenshot(display, dir);
    happy = shot && shot->count(255, 165, 0, 6) > 2000;
  }
  EXPECT_TRUE(happy) << eyes.output();
  if (shot) {
    EXPECT_LT(shot->count(70, 120, 160, 6), 100);
  }
  std::filesystem::copy_file(dir.file("screen.ppm"), std::string(CONBE_BUILD_DIR) + "/eyes_happy_screenshot.ppm",
                             std::filesystem::copy_options::overwrite_existing);

  ASSERT_TRUE(t.wait(10s, [&] { return !images.empty(); }));
  std::lock_guard lock(t.mutex());
  const auto& img = images.back();
  EXPECT_EQ(img.encoding(), "bgr8");
  EXPECT_EQ(img.width(), 480u);
  EXPECT_EQ(img.height(), 240u);
  EXPECT_EQ(img.step(), 480u * 3);
  EXPECT_EQ(img.data().size(), 480u * 240u * 3);
  EXPECT_EQ(eyes.stop(), 0) << eyes.output();
}

TEST_F(Eyes, DisplayWithoutAnXServerIsAConfigurationError) {
  Process eyes({bin("conbe-eyes"), "--params", kConfig, "display:=true"}, {{"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}});
  EXPECT_EQ(eyes.wait(20s), 2) << eyes.output();
  EXPECT_NE(eyes.output().find("$DISPLAY is empty"), std::string::npos) << eyes.output();
}

TEST_F(Eyes, HeadlessPublishesTheImageWithoutADisplay) {
  Process eyes({bin("conbe-eyes"), "--params", kConfig}, {{"DISPLAY", ""}});
  conbe::testing::TestNode t("eyes_headless");
  std::vector<sensor_msgs::msg::Image> images;
  t.collect<sensor_msgs::msg::Image>("eyes/image", conbe::rt::Qos::Sensor, images);
  t.start();
  ASSERT_TRUE(t.wait(30s, [&] { return images.size() >= 2; })) << eyes.output();  // at min_publish_hz
  EXPECT_EQ(eyes.stop(), 0) << eyes.output();
}

// snapshot_dir, headless: conbe-eyes loads its GUI module for the files only (no X server needed);
// the expressed emotion published over DDS leaves eyes_<seq>_Happiness.png with both eyes in it.
TEST_F(Eyes, HeadlessSnapshotsAreWrittenWhenTheEmotionChanges) {
  conbe::testing::TempDir dir;
  const std::string snapshots = dir.file("snapshots");
  Process eyes({bin("conbe-eyes"), "--params", kConfig, "snapshot_dir:=" + snapshots}, {{"DISPLAY", ""}});
  conbe::testing::TestNode t("eyes_snapshot_feeder");
  auto emotion = t.node().publisher<conbe_msgs::msg::EmotionState>("emotion", conbe::rt::Qos::State);
  t.start();
  conbe_msgs::msg::EmotionState e;
  e.frame().seq(7);
  e.frame().header().stamp(conbe::rt::time_from_seconds(3.0));
  e.expressed(2);
  e.probabilities()[2] = 1.0;
  emotion.publish(e);
  const std::string file = snapshots + "/eyes_7_Happiness.png";
  ASSERT_TRUE(conbe::testing::wait_until([&] { return std::filesystem::exists(file) && std::filesystem::file_size(file) > 0; }, 30s))
      << eyes.output();
  EXPECT_EQ(eyes.stop(), 0) << eyes.output();
  std::ifstream png(file, std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), sizeof header);
  EXPECT_EQ(header[1], 'P');  // \x89PNG, then IHDR: width and height, big-endian
  const auto be32 = [&](int at) { return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3]; };
  EXPECT_EQ(be32(16), 2 * 240) << "both eyes side by side";
  EXPECT_EQ(be32(20), 240);
}
