// A minimal component for the runtime's own tests: publishes a latched EmotionState on `emotion`
// at 10 Hz, with the runtime's diagnostics heartbeat. It has no thesis logic on purpose.
// hang_s > 0: its first timer callback blocks that long (a callback that never returns, for the
// forced exit); its stop hook prints "talker stop hook ran" (to stdout, fd 1).
#include "conbe/runtime/node.hpp"

#include <unistd.h>

#include <thread>

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  params.number("rate_hz", 10.0, 0.1, 1000.0, "Hz", "publication rate");
  params.number("hang_s", 0.0, 0.0, 3600.0, "s", "the first timer callback blocks this long (tests of the forced exit)");
  return conbe::rt::run_component("talker", params, argc, argv, [](conbe::rt::Node& node) {
    auto pub = node.publisher<conbe_msgs::msg::EmotionState>("emotion", conbe::rt::Qos::State);
    auto step = std::make_shared<uint64_t>(0);
    const auto period = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / node.params().get_double("rate_hz")));
    const double hang_s = node.params().get_double("hang_s");
    node.every(period, [pub, step, hang_s, &node] {
      if (hang_s > 0 && *step == 0) {
        node.log().info("hanging in a callback for ", hang_s, " s");
        std::this_thread::sleep_for(std::chrono::duration<double>(hang_s));
      }
      conbe_msgs::msg::EmotionState e;
      e.probabilities({1, 0, 0, 0, 0, 0});
      e.step((*step)++);
      pub.publish(e);
    });
    node.on_stop([] {
      static constexpr char kLine[] = "talker stop hook ran\n";
      [[maybe_unused]] const ssize_t n = ::write(STDOUT_FILENO, kLine, sizeof(kLine) - 1);
    });
  });
}
