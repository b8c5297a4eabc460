// conbe-cognition as a real process: fed motivation and features/hand over DDS, it publishes the
// same factors as the library computes for the same inputs (trained from the same config, or from
// saved maps); it skips unjoined frames and NaN inputs; bad pattern files stop it with file and line.
#include "cognition_params.hpp"
#include "conbe/cognition/som_input.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"

#include <Factors.h>
#include <Features.h>
#include <Motivation.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <condition_variable>
#include <filesystem>
#include <cstdlib>
#include <limits>
#include <map>
#include <mutex>
#include <thread>

using namespace std::chrono_literals;
using conbe::testing::bin;
using conbe::testing::Process;

namespace {

const std::string kConfig = std::string(CONBE_SOURCE_DIR) + "/bringup/config/cognition.yaml";

struct Input {
  uint64_t seq;
  conbe::cognition::RawInput raw;
};

conbe_msgs::msg::FrameRef frame(uint64_t seq) {
  conbe_msgs::msg::FrameRef f;
  f.seq(seq);
  f.header().frame_id("hand_camera");
  f.header().stamp(conbe::rt::time_from_seconds(1.0 + static_cast<double>(seq) / 30.0));
  return f;
}

conbe_msgs::msg::Motivation motivation_msg(const Input& in) {
  conbe_msgs::msg::Motivation m;
  m.frame(frame(in.seq));
  m.value(in.raw.motivation);
  m.slope(in.raw.motivation_slope_per_s);
  m.value_positive(in.raw.motivation_positive);
  m.slope_positive(in.raw.slope_positive);
  return m;
}

conbe_msgs::msg::Features features_msg(const Input& in) {
  conbe_msgs::msg::Features f;
  f.frame(frame(in.seq));
  f.camera("hand");
  f.width(80);
  f.height(60);
  f.green().ratio(in.raw.green_ratio);
  f.green().pixel_count(static_cast<uint32_t>(in.raw.green_ratio * 4800));
  f.blue().ratio(in.raw.blue_ratio);
  f.flesh().ratio(in.raw.flesh_ratio);
  return f;
}

std::vector<Input> inputs() {
  std::vector<Input> out;
  for (uint64_t i = 0; i < 12; ++i) {
    Input in{i, {}};
    const double a = static_cast<double>(i) / 11.0;
    in.raw.motivation_positive = i < 6;
    in.raw.motivation = i < 6 ? 2.0 * a : -1.5 * a;
    in.raw.slope_positive = i % 3 != 0;
    in.raw.motivation_slope_per_s = (i % 3 != 0 ? 1.0 : -1.0) * 0.3 * a;
    in.raw.green_ratio = i < 6 ? 0.05 + 0.1 * static_cast<double>(i) : 0.0;
    in.raw.blue_ratio = i < 6 ? 0.0 : 0.04 * static_cast<double>(i - 5);
    in.raw.flesh_ratio = i == 3 ? 0.1 : 0.002;
    out.push_back(in);
  }
  return out;
}

/// The test's own participant: publishes the inputs, collects the factors.
class Feeder {
 public:
  Feeder() {
    std::vector<std::string> args{"cognition-feeder"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    conbe::rt::NodeOptions options;
    options.install_signal_handlers = false;
    options.heartbeat = false;
    node_ = std::make_unique<conbe::rt::Node>("cognition_feeder", conbe::rt::Parameters{},
                                              static_cast<int>(argv.size()), argv.data(), options);
    motivation_ = node_->publisher<conbe_msgs::msg::Motivation>("motivation", conbe::rt::Qos::Pipeline);
    features_ = node_->publisher<conbe_msgs::msg::Features>("features/hand", conbe::rt::Qos::Pipeline);
    node_->subscribe<conbe_msgs::msg::Factors>("factors", conbe::rt::Qos::Pipeline, [this](const conbe_msgs::msg::Factors& f) {
      std::lock_guard lock(mutex_);
      factors_[f.frame().seq()] = f;
      cv_.notify_all();
    });
    spinner_ = std::thread([this] { node_->spin(); });
  }
  ~Feeder() {
    node_->shutdown();
    spinner_.join();
  }
  bool wait_matched(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (motivation_.matched_subscribers() > 0 && features_.matched_subscribers() > 0 && subscribed()) {
        std::this_thread::sleep_for(300ms);  // let the factors writer match our reader too (volatile QoS)
        return true;
      }
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }
  void send_motivation(const Input& in) { motivation_.publish(motivation_msg(in)); }
  void send_features(const Input& in) { features_.publish(features_msg(in)); }
  std::map<uint64_t, conbe_msgs::msg::Factors> wait_for(std::size_t n, std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return factors_.size() >= n; });
    return factors_;
  }

 private:
  bool subscribed() const {
    for (const auto& e : node_->endpoints())
      if (e.topic == "rt/conbe/factors" && e.is_publisher && e.participant != "cognition_feeder") return true;
    return false;
  }
  std::unique_ptr<conbe::rt::Node> node_;
  conbe::rt::Publisher<conbe_msgs::msg::Motivation> motivation_;
  conbe::rt::Publisher<conbe_msgs::msg::Features> features_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<uint64_t, conbe_msgs::msg::Factors> factors_;
  std::thread spinner_;
};

/// The library's view of the same config file and overrides.
conbe::cognition::CognitionSettings settings(const std::vector<std::string>& overrides = {}) {
  conbe::rt::Parameters params;
  conbe::cognition::declare_cognition_parameters(params);
  params.load(kConfig, overrides);
  return conbe::cognition::read_cognition_settings(params);
}

void expect_same_as_library(const std::map<uint64_t, conbe_msgs::msg::Factors>& got,
                            const conbe::cognition::Cognition& library, const conbe::cognition::InputRanges& ranges,
                            const std::vector<Input>& sent) {
  for (const Input& in : sent) {
    const auto it = got.find(in.seq);
    ASSERT_NE(it, got.end()) << "no factors for frame " << in.seq;
    const Eigen::VectorXd x = conbe::cognition::som_input(in.raw, ranges);
    const auto want = library.evaluate(x);
    const auto& f = it->second;
    for (std::size_t j = 0; j < 6; ++j) EXPECT_EQ(f.affective()[j], want.affective[j]) << in.seq << " e" << j;
    for (std::size_t k = 0; k < 9; ++k) EXPECT_EQ(f.behavioral()[k], want.behavioral[k]) << in.seq << " b" << k;
    for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(f.som_input()[k], x[static_cast<Eigen::Index>(k)]) << in.seq;
    const auto& bg = library.behavior_map().som.grid();
    const auto& eg = library.emotion_map().som.grid();
    EXPECT_EQ(f.behavior_bmu().row() * bg.cols() + f.behavior_bmu().col(), want.behavior_bmu) << in.seq;
    EXPECT_EQ(f.emotion_bmu().row() * eg.cols() + f.emotion_bmu().col(), want.emotion_bmu) << in.seq;
    EXPECT_EQ(f.frame().header().frame_id(), "hand_camera");
  }
}

class CognitionProcess : public ::testing::Test {
 protected:
  void SetUp() override { setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1); }
};

TEST_F(CognitionProcess, PublishesTheLibrarysFactorsForEachJoinedFrame) {
  Process p({bin("conbe-cognition"), "--params", kConfig});
  ASSERT_TRUE(p.wait_for_output("joining", 60s)) << p.output();
  Feeder feeder;
  ASSERT_TRUE(feeder.wait_matched(30s)) << p.output();

  const auto all = inputs();
  std::vector<Input> joined;
  for (const Input& in : all) {
    if (in.seq == 4) {  // motivation without its features: never joined, never published
      feeder.send_motivation(in);
      continue;
    }
    if (in.seq % 2 == 0) {
      feeder.send_features(in);
      feeder.send_motivation(in);
    } else {
      feeder.send_motivation(in);
      feeder.send_features(in);
    }
    joined.push_back(in);
  }
  // A NaN input is rejected with a warning, not published.
  Input bad = all.back();
  bad.seq = 100;
  bad.raw.green_ratio = std::numeric_limits<double>::quiet_NaN();
  feeder.send_motivation(bad);
  feeder.send_features(bad);
  Input last = all.front();
  last.seq = 101;
  feeder.send_features(last);
  feeder.send_motivation(last);
  joined.push_back(last);

  const auto got = feeder.wait_for(joined.size(), 30s);
  EXPECT_EQ(got.size(), joined.size()) << p.output();
  EXPECT_EQ(got.count(4), 0u);
  EXPECT_EQ(got.count(100), 0u);
  EXPECT_TRUE(p.wait_for_output("frame 100 rejected: green pixel ratio is NaN", 10s)) << p.output();

  const auto s = settings();
  const auto library = conbe::cognition::make_cognition(s);
  expect_same_as_library(got, library, s.ranges, joined);
  EXPECT_EQ(p.stop(20s), 0) << p.output();
}

TEST_F(CognitionProcess, LoadsSavedMapsInsteadOfTraining) {
  conbe::testing::TempDir dir;
  // Maps trained with another seed than the config's, saved, then given to the process.
  const auto s = settings({"seed:=77"});
  const auto library = conbe::cognition::make_cognition(s);
  conbe::som::save_map(dir.file("b.som"), library.behavior_map());
  conbe::som::save_map(dir.file("e.som"), library.emotion_map());
  Process p({bin("conbe-cognition"), "--params", kConfig, "behavior_map_file:=" + dir.file("b.som"),
             "emotion_map_file:=" + dir.file("e.som")});
  ASSERT_TRUE(p.wait_for_output("joining", 60s)) << p.output();
  EXPECT_NE(p.output().find("loaded behavior map 30x30"), std::string::npos) << p.output();
  Feeder feeder;
  ASSERT_TRUE(feeder.wait_matched(30s)) << p.output();
  const auto sent = inputs();
  for (const Input& in : sent) {
    feeder.send_motivation(in);
    feeder.send_features(in);
  }
  const auto got = feeder.wait_for(sent.size(), 30s);
  expect_same_as_library(got, library, s.ranges, sent);
  // 20 s: in a full run at load its orderly stop once took longer than the default 5 s (SIGKILL, 137).
  EXPECT_EQ(p.stop(20s), 0) << p.output();
}

TEST_F(CognitionProcess, MalformedPatternFileStopsItWithFileAndLine) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("bad.csv",
                                     "class,Moti_flag,Moti_value,Moti_slope_flag,Moti_slope_value,Green,Blue,Flesh\n"
                                     "Neutral,1,0.01,1,0.001,0.05,0.001\n");
  Process p({bin("conbe-cognition"), "--params", kConfig, "emotion_patterns:=" + file});
  const auto code = p.wait(60s);
  EXPECT_EQ(code, 2) << p.output();
  EXPECT_NE(p.output().find(file + ":2: expected 8 comma-separated fields"), std::string::npos) << p.output();
}

TEST_F(CognitionProcess, MapFileOfTheWrongClassesIsRefused) {
  conbe::testing::TempDir dir;
  const auto library = conbe::cognition::make_cognition(settings({"map_rows:=4", "map_cols:=4", "sigma0:=2"}));
  conbe::som::save_map(dir.file("e.som"), library.emotion_map());
  Process p({bin("conbe-cognition"), "--params", kConfig, "behavior_map_file:=" + dir.file("e.som"),
             "emotion_map_file:=" + dir.file("e.som")});
  EXPECT_EQ(p.wait(30s), 2) << p.output();
  EXPECT_NE(p.output().find("behavior map is labelled with other classes"), std::string::npos) << p.output();
}

TEST_F(CognitionProcess, BadParameterExitsTwo) {
  Process p({bin("conbe-cognition"), "--params", kConfig, "topology:=round"});
  EXPECT_EQ(p.wait(30s), 2) << p.output();
  EXPECT_NE(p.output().find("parameter 'topology': unknown SOM topology 'round'"), std::string::npos) << p.output();
}

}  // namespace

namespace {

TEST(SomTool, TrainsTheSameMapsAsTheLibraryPrintsJsonAndDraws) {
  conbe::testing::TempDir dir;
  Process p({bin("conbe-som"), "--params", kConfig, "--json", "--sizes", "5,8", "--out", dir.file("pics"),
             "--save-behavior", dir.file("b.som"), "--save-emotion", dir.file("e.som")});
  ASSERT_EQ(p.wait(120s), 0) << p.output();
  const std::string out = p.output();
  const auto j = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_EQ(j["behavior"]["rows"], 30);
  EXPECT_LT(j["behavior"]["quantization_error"].get<double>(), 0.01);
  EXPECT_EQ(j["behavior"]["topographic_error"].get<double>(), 0.0);
  EXPECT_EQ(j["emotion"]["bmus"]["Happiness"]["label"], "Happiness");
  EXPECT_EQ(j["qe_vs_size"].size(), 2u);
  EXPECT_EQ(j["behavior"]["qe_per_epoch"].size(), 201u);
  for (const char* png : {"behavior_map.png", "emotion_map.png", "behavior_umatrix.png", "emotion_planes.png",
                          "qe_training.png", "qe_map_size.png", "behavior_approach_weights.png",
                          "emotion_happiness_weights.png", "affective_factors.png"}) {
    EXPECT_TRUE(std::filesystem::file_size(dir.file("pics") + "/" + png) > 1000) << png;
  }
  // The saved maps are bit for bit those conbe-cognition trains.
  const auto library = conbe::cognition::make_cognition(settings());
  EXPECT_EQ(conbe::som::map_to_text(conbe::som::load_map(dir.file("b.som"))), conbe::som::map_to_text(library.behavior_map()));
  EXPECT_EQ(conbe::som::map_to_text(conbe::som::load_map(dir.file("e.som"))), conbe::som::map_to_text(library.emotion_map()));
}

TEST(SomTool, RejectsAMalformedPatternFile) {
  conbe::testing::TempDir dir;
  const std::string file = dir.write("b.csv", "class,Moti_flag\n");
  Process p({bin("conbe-som"), "behavior_patterns:=" + file});
  EXPECT_EQ(p.wait(60s), 2) << p.output();
  EXPECT_NE(p.output().find(file + ":1: header must be"), std::string::npos) << p.output();
}

}  // namespace
