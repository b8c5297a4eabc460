// replay -> dopamine -> motivation as real processes: identical outputs, bit for bit, in realtime,
// x10 and lockstep (payloads compared without source_publish_time_ns, the only wall-clock field).

#include "conbe/dataset/generator.hpp"
#include "conbe/testing/process.hpp"
#include "conbe/testing/temp_dir.hpp"
#include "recorder.hpp"

#include <gtest/gtest.h>

#include <cstring>

using namespace std::chrono_literals;

namespace {

struct PipelineRun {
  std::vector<conbe_msgs::msg::Dopamine> dopamine;
  std::vector<conbe_msgs::msg::Motivation> motivation;
  std::string replay_output;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_frame(const conbe_msgs::msg::FrameRef& a, const conbe_msgs::msg::FrameRef& b) {
  return a.seq() == b.seq() && a.header().frame_id() == b.header().frame_id() &&
         a.header().stamp().sec() == b.header().stamp().sec() && a.header().stamp().nanosec() == b.header().stamp().nanosec();
}

class ReplayPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<conbe::testing::TempDir>();
    conbe::dataset::ScenarioOptions o;
    o.condition = 1;
    o.duration_s = 4.0;  // 120 frames per camera: every phase, a few seconds
    frames_ = conbe::dataset::generate_dataset(o, dir_->file("c1"), "c1", conbe::dataset::FrameFormat::Avi);
  }
  static void TearDownTestSuite() { dir_.reset(); }

  PipelineRun run(const std::vector<std::string>& replay_args) {
    recorder_.clear();
    conbe::testing::Process dopamine({conbe::testing::bin("conbe-dopamine")});
    conbe::testing::Process motivation({conbe::testing::bin("conbe-motivation")});
    EXPECT_TRUE(recorder_.wait_for_publishers({"rt/conbe/dopamine", "rt/conbe/motivation"}, 20s));
    std::vector<std::string> argv{conbe::testing::bin("conbe-replay"), "dataset:=" + dir_->file("c1")};
    argv.insert(argv.end(), replay_args.begin(), replay_args.end());
    conbe::testing::Process replay(argv);
    const auto code = replay.wait(120s);
    EXPECT_EQ(code, 0) << replay.output();
    EXPECT_TRUE(recorder_.wait_for_motivation(static_cast<std::size_t>(frames_), 10s));
    std::this_thread::sleep_for(200ms);
    PipelineRun r{recorder_.dopamine(), recorder_.motivation(), replay.output()};
    dopamine.stop();
    motivation.stop();
    return r;
  }

  static void expect_identical(const PipelineRun& a, const PipelineRun& b, const char* what) {
    ASSERT_EQ(a.motivation.size(), b.motivation.size()) << what;
    ASSERT_EQ(a.dopamine.size(), b.dopamine.size()) << what;
    for (std::size_t i = 0; i < a.dopamine.size(); ++i) {
      const auto &x = a.dopamine[i], &y = b.dopamine[i];
      ASSERT_TRUE(same_frame(x.frame(), y.frame())) << what << " dopamine " << i;
      ASSERT_TRUE(same_bits(x.positive(), y.positive()) && same_bits(x.negative(), y.negative()) &&
                  same_bits(x.total(), y.total()) && same_bits(x.omega_n(), y.omega_n()) && same_bits(x.zeta(), y.zeta()) &&
                  same_bits(x.t_c_s(), y.t_c_s()) && x.condition() == y.condition() && x.phase() == y.phase())
          << what << " dopamine " << i;
    }
    for (std::size_t i = 0; i < a.motivation.size(); ++i) {
      const auto &x = a.motivation[i], &y = b.motivation[i];
      ASSERT_TRUE(same_frame(x.frame(), y.frame())) << what << " motivation " << i;
      ASSERT_TRUE(same_bits(x.value(), y.value()) && same_bits(x.slope(), y.slope()) &&
                  x.value_positive() == y.value_positive() && x.slope_positive() == y.slope_positive())
          << what << " motivation " << i;
    }
  }

  static std::unique_ptr<conbe::testing::TempDir> dir_;
  static long frames_;
  conbe::testing::PipelineRecorder recorder_;
};

std::unique_ptr<conbe::testing::TempDir> ReplayPipeline::dir_;
long ReplayPipeline::frames_ = 0;

TEST_F(ReplayPipeline, RealtimeScaledAndLockstepAreBitIdentical) {
  const PipelineRun lockstep = run({"mode:=lockstep"});
  ASSERT_EQ(lockstep.motivation.size(), static_cast<std::size_t>(frames_)) << lockstep.replay_output;
  for (std::size_t i = 0; i < lockstep.motivation.size(); ++i) {
    EXPECT_EQ(lockstep.motivation[i].frame().seq(), i);  // nothing lost, in order
    EXPECT_EQ(lockstep.motivation[i].frame().header().frame_id(), "hand_camera");
    EXPECT_GT(lockstep.motivation[i].frame().source_publish_time_ns(), 0);
  }
  // Condition 1: the ball is seen, approaches and is held: the motivation ends clearly positive.
  EXPECT_GT(lockstep.motivation.back().value(), 0.2);
  EXPECT_TRUE(lockstep.motivation.back().value_positive());

  const PipelineRun scaled = run({"mode:=scaled", "speed:=10"});
  expect_identical(lockstep, scaled, "x10 vs lockstep");
  const PipelineRun realtime = run({"mode:=realtime"});
  expect_identical(lockstep, realtime, "realtime vs lockstep");
}

}  // namespace
