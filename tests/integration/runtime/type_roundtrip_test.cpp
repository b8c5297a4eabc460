// Every topic type, published by this process through the runtime, is received intact by another
// process (conbe-monitor echo --json) over real Fast DDS: the JSON it prints equals the sample's.
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/testing/process.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <thread>

namespace {

using namespace std::chrono_literals;

conbe_msgs::msg::FrameRef frame(uint64_t seq) {
  conbe_msgs::msg::FrameRef f;
  f.header().stamp(conbe::rt::time_from_ns(1'000'000'123 + static_cast<int64_t>(seq)));
  f.header().frame_id("hand_camera");
  f.seq(seq);
  f.source_publish_time_ns(-42);
  return f;
}

class TypeRoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("ROS_DOMAIN_ID", std::to_string(conbe::testing::unique_domain_id()).c_str(), 1);
    conbe::rt::NodeOptions options;
    options.install_signal_handlers = false;
    char name[] = "roundtrip";
    char* argv[] = {name, nullptr};
    node_ = std::make_unique<conbe::rt::Node>("roundtrip", conbe::rt::Parameters{}, 1, argv, options);
  }

  /// Publishes `msg` on `topic` until conbe-monitor has printed one sample, and returns what it printed.
  template <class T> std::string echo(const std::string& topic, conbe::rt::Qos qos, const T& msg) {
    auto pub = node_->publisher<T>(topic, qos);
    conbe::testing::Process monitor({conbe::testing::bin("conbe-monitor"), "echo", topic, "--json", "--count", "1"});
    for (int i = 0; i < 300 && monitor.running(); ++i) {
      pub.publish(msg);
      std::this_thread::sleep_for(50ms);
    }
    EXPECT_EQ(monitor.wait(10s), 0) << monitor.output();
    const std::string out = monitor.output();
    const auto start = out.find('{');
    const auto end = out.find('\n', start);
    return start == std::string::npos ? out : out.substr(start, end - start);
  }

  template <class T> void expect_intact(const std::string& topic, conbe::rt::Qos qos, const T& msg) {
    EXPECT_EQ(echo(topic, qos, msg), conbe::rt::to_json(msg)) << topic;
  }

  std::unique_ptr<conbe::rt::Node> node_;
};

conbe_msgs::msg::ColorClass color(double base) {
  conbe_msgs::msg::ColorClass c;
  c.pixel_count(static_cast<uint32_t>(base * 100));
  c.ratio(base / 10);
  c.present(true);
  c.feeling_distance_cm(base * 3);
  c.moved(base > 2);
  conbe_msgs::msg::Blob b;
  b.x(1);
  b.y(2);
  b.width(3);
  b.height(4);
  b.area_px(12);
  b.centroid_x(2.5);
  b.centroid_y(base);
  b.radius_px(1.75);
  c.blobs({b, b});
  return c;
}

}  // namespace

TEST_F(TypeRoundTrip, Features) {
  conbe_msgs::msg::Features m;
  m.frame(frame(7));
  m.camera(conbe::rt::bounded<16>("hand"));
  m.width(80);
  m.height(60);
  m.red(color(1));
  m.flesh(color(2));
  m.green(color(3));
  m.blue(color(4));
  expect_intact("features/hand", conbe::rt::Qos::Pipeline, m);
}

TEST_F(TypeRoundTrip, DopamineAndMotivation) {
  conbe_msgs::msg::Dopamine d;
  d.frame(frame(8));
  d.positive(0.5);
  d.negative(-0.25);
  d.total(0.25);
  d.omega_n(3);
  d.zeta(0.7);
  d.t_c_s(1.5);
  d.condition(3);
  d.phase(2);
  expect_intact("dopamine", conbe::rt::Qos::Pipeline, d);
  conbe_msgs::msg::Motivation m;
  m.frame(frame(9));
  m.value(0.45);
  m.slope(-0.003);
  m.value_positive(true);
  m.slope_positive(false);
  expect_intact("motivation", conbe::rt::Qos::Pipeline, m);
}

TEST_F(TypeRoundTrip, Factors) {
  conbe_msgs::msg::Factors m;
  m.frame(frame(10));
  for (size_t i = 0; i < 6; ++i) m.affective()[i] = 0.1 * static_cast<double>(i);
  for (size_t i = 0; i < 9; ++i) m.behavioral()[i] = 0.05 * static_cast<double>(i);
  for (size_t i = 0; i < 7; ++i) m.som_input()[i] = 1.0 / static_cast<double>(i + 1);
  m.behavior_bmu().row(3);
  m.behavior_bmu().col(29);
  m.emotion_bmu().row(11);
  expect_intact("factors", conbe::rt::Qos::Pipeline, m);
}

TEST_F(TypeRoundTrip, EmotionBehaviorAndMatrixAreLatched) {
  conbe_msgs::msg::EmotionState e;
  e.frame(frame(11));
  e.probabilities({0.5, 0.1, 0.1, 0.1, 0.1, 0.1});
  e.expressed(0);
  e.step(11);
  expect_intact("emotion", conbe::rt::Qos::State, e);
  conbe_msgs::msg::BehaviorState b;
  b.frame(frame(12));
  b.probabilities({0.2, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1});
  b.selected(0);
  b.emotion(2);
  b.step(12);
  expect_intact("behavior", conbe::rt::Qos::State, b);
  conbe_msgs::msg::TransitionMatrix t;
  t.frame(frame(13));
  t.rows(2);
  t.cols(2);
  t.column_major({0.9, 0.1, 0.2, 0.8});
  expect_intact("emotion/matrix", conbe::rt::Qos::State, t);
}

TEST_F(TypeRoundTrip, JointTargetsStatesAndServoStates) {
  conbe_msgs::msg::JointTargets t;
  t.frame(frame(14));
  t.name({conbe::rt::bounded<32>("head_yaw"), conbe::rt::bounded<32>("head_pitch")});
  t.position_rad({0.25, -0.5});
  t.velocity_rad_s({1.0, 2.0});
  t.torque_limit_ratio({0.5, 1.0});
  expect_intact("joint_targets/head", conbe::rt::Qos::Command, t);

  sensor_msgs::msg::JointState js;
  js.header().stamp(conbe::rt::time_from_ns(5));
  js.header().frame_id("base");
  js.name({"arm_joint1", "arm_joint2"});
  js.position({0.1, 0.2});
  js.velocity({0.0, -0.1});
  js.effort({0.3, 0.4});
  expect_intact("joint_states", conbe::rt::Qos::Pipeline, js);

  conbe_msgs::msg::ServoStates ss;
  conbe_msgs::msg::ServoState s;
  s.joint(conbe::rt::bounded<32>("arm_joint1"));
  s.id(1);
  s.model_number(117);
  s.temperature_c(41);
  s.voltage_v(12.1);
  s.load_ratio(-0.2);
  s.error_bits(0x24);
  s.torque_enabled(true);
  s.responding(true);
  s.timeouts(3);
  ss.servos({s});
  ss.cycles(99);
  ss.last_cycle_s(0.0018);
  expect_intact("servo_states", conbe::rt::Qos::Pipeline, ss);
}

TEST_F(TypeRoundTrip, ImageAndDiagnostics) {
  sensor_msgs::msg::Image img;
  img.header().frame_id("eyes");
  img.height(2);
  img.width(3);
  img.encoding("bgr8");
  img.step(9);
  img.data(std::vector<uint8_t>(18, 7));
  expect_intact("eyes/image", conbe::rt::Qos::Sensor, img);

  diagnostic_msgs::msg::DiagnosticArray d;
  diagnostic_msgs::msg::DiagnosticStatus s;
  s.level(1);
  s.name("roundtrip-test");
  s.message("warned");
  s.hardware_id("host");
  diagnostic_msgs::msg::KeyValue kv;
  kv.key("k");
  kv.value("v");
  s.values({kv});
  d.status({s});
  expect_intact("diagnostics_test", conbe::rt::Qos::Diagnostics, d);
}

TEST(Validate, RefusesBoundViolations) {
  conbe_msgs::msg::JointTargets t;
  t.name(std::vector<eprosima::fastrtps::fixed_string<32>>(17));
  t.position_rad(std::vector<double>(17));
  t.velocity_rad_s(std::vector<double>(17));
  t.torque_limit_ratio(std::vector<double>(17));
  EXPECT_THROW(conbe::rt::validate(t), std::invalid_argument);
  conbe_msgs::msg::JointTargets mismatched;
  mismatched.name({conbe::rt::bounded<32>("a")});
  EXPECT_THROW(conbe::rt::validate(mismatched), std::invalid_argument);
  EXPECT_THROW(static_cast<void>(conbe::rt::bounded<4>("toolong")), std::invalid_argument);
}
