// conbe-mcap-play: plays an MCAP recording back onto the DDS graph, every recorded topic as it was
// (like `ros2 bag play`), to look at a run again in the dashboard or feed tools. The bytes go out as
// they were recorded (topics as bytes, raw_message.hpp), paced by their log times.
//   conbe-mcap-play FILE [--topics PATTERN...] [speed:=X] [settle_s:=S]
// Each topic gets the QoS its recorded publishers offered (reliable/transient-local from the
// channel's offered_qos_profiles). Ends when the file ends.
#include "conbe/mcap/reader.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/schema_registry.hpp"

#include <CLI/CLI.hpp>
#include <fnmatch.h>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <thread>

namespace {

struct StopPlaying {};

conbe::rt::Qos qos_of(const conbe::mcap::Channel& ch) {
  const auto it = ch.metadata.find("offered_qos_profiles");
  const std::string q = it == ch.metadata.end() ? "" : it->second;
  if (q.find("best_effort") != std::string::npos) return conbe::rt::Qos::Sensor;
  if (q.find("transient_local") != std::string::npos) return conbe::rt::Qos::State;
  return conbe::rt::Qos::Pipeline;
}

struct Player {
  conbe::rt::Node* node = nullptr;
  std::string file;
  double speed = 1.0;
  std::map<uint16_t, conbe::rt::RawPublisher> publishers;  // channel id -> writer
  std::atomic<bool> stop{false};
  std::thread thread;
  uint64_t published = 0;

  void play() {
    try {
      const auto reader = conbe::mcap::Reader::open(file);
      const auto start = std::chrono::steady_clock::now();
      uint64_t first_ns = 0;
      bool first = true;
      reader.scan([&](const conbe::mcap::MessageView& m) {
        if (stop) throw StopPlaying{};
        const auto pub = publishers.find(m.channel.id);
        if (pub == publishers.end()) return;
        if (first) first_ns = m.header.log_time_ns, first = false;
        // As recorded: the message's place on the log-time axis, scaled by `speed`.
        const auto due = start + std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>(m.header.log_time_ns - first_ns) / speed));
        while (std::chrono::steady_clock::now() < due) {
          if (stop) throw StopPlaying{};
          std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
        }
        pub->second.publish(conbe::rt::RawMessage{{m.data.begin(), m.data.end()}});
        ++published;
      });
      node->log().info("played ", published, " messages of ", file);
      node->shutdown(0);
    } catch (const StopPlaying&) {
    } catch (const std::exception& e) {
      node->log().error(file, ": ", e.what());
      node->shutdown(1);
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  params.number("speed", 1.0, 0.01, 1000.0, "x", "recorded seconds per wall second")
      .number("settle_s", 1.0, 0.0, 60.0, "s", "after creating the writers, time for subscribers to match them");
  std::string file;
  std::vector<std::string> topics;
  auto options = conbe::rt::NodeOptions::described("Plays an MCAP recording back: every recorded topic as it was");
  options.heartbeat = false;  // /diagnostics is played as bytes
  options.command_line = [&](CLI::App& app) {
    app.add_option("file", file, "the MCAP recording (with a summary: conbe-record --recover one without)")->required();
    app.add_option("--topics", topics, "only these topics (shell wildcards)");
  };
  return conbe::rt::run_component("mcap_play", params, argc, argv, [&](conbe::rt::Node& node) {
    auto p = std::make_shared<Player>();
    p->node = &node;
    p->file = file;
    p->speed = node.params().get_double("speed");
    const auto summary = conbe::mcap::Reader::open(file).read_summary();
    if (!summary) throw std::runtime_error(file + " has no summary (conbe-record --recover " + file + " writes one)");
    for (const auto& [id, ch] : summary->channels) {
      bool wanted = topics.empty();
      for (const auto& t : topics) wanted = wanted || ::fnmatch(t.c_str(), ch.topic.c_str(), 0) == 0;
      const auto s = summary->schemas.find(ch.schema_id);
      const conbe::rt::Schema* schema = s == summary->schemas.end() ? nullptr : conbe::rt::find_schema(s->second.name);
      if (!wanted) continue;
      if (!schema || ch.message_encoding != "cdr") {
        node.log().warn("not playing ", ch.topic, ": not a conbe type in cdr");
        continue;
      }
      p->publishers[id] = node.raw_publisher("rt" + ch.topic, schema->dds_name, qos_of(ch));
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(node.params().get_double("settle_s")));
    node.log().info("playing ", file, " (", p->publishers.size(), " topics) at x", p->speed);
    p->thread = std::thread([p] { p->play(); });
    node.on_stop([p] {
      p->stop = true;
      if (p->thread.joinable()) p->thread.join();
    });
  }, options);
}
