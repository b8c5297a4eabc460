// A minimal subscriber for the runtime's and the launcher's own tests: takes `emotion` (the talker's
// topic) with the Pipeline profile and prints "pid P heard step N" for each sample. While the file
// `hang_file` exists, its callback blocks (polling the file): the DDS thread that delivered the sample
// is then busy, not waiting on its shared-memory port, which is how a process killed in the middle of
// its work leaves that port (the restart-rejoin test of issue 13); with hang_in_timer a timer blocks
// instead, and the DDS threads keep filling the reader's history. With --deep-receive-buffers it
// buffers as conbe-record does (NodeOptions::deep_receive_buffers). It has no thesis logic on purpose.
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>

namespace {

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes<EmotionState>("emotion", Qos::Pipeline, "the talker's steps")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  // Read before the node is made, which sizes its buffers; declared so that the command line takes it.
  auto options = conbe::rt::with_interface({}, declared_topics());
  if (std::any_of(argv + 1, argv + argc, [](const char* a) { return std::string(a) == "--deep-receive-buffers"; }))
    options.deep_receive_buffers = true;
  options.command_line = [](CLI::App& app) { app.add_flag("--deep-receive-buffers")->description("buffer as conbe-record does"); };
  params.text("hang_file", std::string(), "while this file exists the subscription callback blocks")
      .flag("hang_in_timer", false, "block in a timer on the spin thread instead: the DDS threads keep receiving");
  return conbe::rt::run_component("listener", params, argc, argv, [](conbe::rt::Node& node) {
    const std::string hang_file = node.params().get_string("hang_file");
    const bool in_timer = node.params().get_bool("hang_in_timer");
    auto hang = [hang_file, &node] {
      if (hang_file.empty() || !std::filesystem::exists(hang_file)) return;
      node.log().info("hanging in a callback while ", hang_file, " exists");
      while (std::filesystem::exists(hang_file)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    };
    node.subscribe<conbe_msgs::msg::EmotionState>(
        "emotion", conbe::rt::Qos::Pipeline, [hang, in_timer, &node](const conbe_msgs::msg::EmotionState& e) {
          node.log().info("pid ", getpid(), " heard step ", e.step());
          if (!in_timer) hang();
        });
    if (in_timer) node.every(std::chrono::milliseconds(20), hang);
  }, options);
}
