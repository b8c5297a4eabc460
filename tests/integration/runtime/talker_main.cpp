// A minimal component for the runtime's own tests: publishes a latched EmotionState on `emotion`
// at 10 Hz, with the runtime's diagnostics heartbeat. It has no thesis logic on purpose.
#include "conbe/runtime/node.hpp"

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  params.number("rate_hz", 10.0, 0.1, 1000.0, "Hz", "publication rate");
  return conbe::rt::run_component("talker", params, argc, argv, [](conbe::rt::Node& node) {
    auto pub = node.publisher<conbe_msgs::msg::EmotionState>("emotion", conbe::rt::Qos::State);
    auto step = std::make_shared<uint64_t>(0);
    const auto period = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / node.params().get_double("rate_hz")));
    node.every(period, [pub, step] {
      conbe_msgs::msg::EmotionState e;
      e.probabilities({1, 0, 0, 0, 0, 0});
      e.step((*step)++);
      pub.publish(e);
    });
  });
}
