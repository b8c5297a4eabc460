// conbe-record: records every topic (or those of --topics) as ROS 2 does, to MCAP (profile ros2,
// cdr messages, ros2msg schemas from the schema registry), through the topics-as-bytes API.
//   conbe-record [-o FILE] [--topics PATTERN...] [compression:=zstd|lz4|none] [launch_file:=FILE]
//   conbe-record --recover FILE [-o OUT]    rewrites a recording whose recorder died, with a summary
#include "conbe/mcap/recover.hpp"
#include "conbe/record/frame_stamp.hpp"
#include "conbe/record/recording.hpp"
#include "conbe/record/run_metadata.hpp"
#include "conbe/runtime/topic_filter.hpp"
#include "conbe/runtime/command_line.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/schema_registry.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <ctime>
#include <iostream>
#include <memory>
#include <set>

namespace {

using Clock = std::chrono::system_clock;

uint64_t now_ns() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count());
}

std::string default_output() {
  const std::time_t t = Clock::to_time_t(Clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char name[64];
  std::strftime(name, sizeof name, "conbe_%Y%m%d_%H%M%S.mcap", &tm);
  return name;
}

/// What rosbag2 stores as a channel's offered_qos_profiles: one entry per publisher. History and
/// depth are not announced through discovery, so they are "unknown" and 0, as rosbag2 writes them.
std::string offered_qos(const conbe::rt::EndpointInfo& e) {
  return std::string("- history: unknown\n  depth: 0\n") + "  reliability: " + (e.reliable ? "reliable" : "best_effort") +
         "\n  durability: " + (e.transient_local ? "transient_local" : "volatile") +
         "\n  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n  lifespan:\n    sec: 2147483647\n    nsec: 4294967295\n"
         "  liveliness: automatic\n  liveliness_lease_duration:\n    sec: 2147483647\n    nsec: 4294967295\n"
         "  avoid_ros_namespace_conventions: false\n";
}

/// The QoS that matches every publisher of `dds_topic` seen so far and gets what it offers: a
/// latched topic (every publisher transient local: SOM maps, parameters) is read transient local,
/// keeping every publisher's latched sample (StateAll), so what was published before the recorder
/// started is recorded too; a reliable one reliably; best effort if any publisher is (a reader
/// asking for more than a writer offers does not match it).
conbe::rt::Qos reader_qos(const std::vector<conbe::rt::EndpointInfo>& endpoints, const std::string& dds_topic) {
  bool reliable = true, transient_local = true;
  for (const auto& e : endpoints) {
    if (!e.is_publisher || e.topic != dds_topic) continue;
    reliable = reliable && e.reliable;
    transient_local = transient_local && e.transient_local;
  }
  if (!reliable) return conbe::rt::Qos::Sensor;
  return transient_local ? conbe::rt::Qos::StateAll : conbe::rt::Qos::Pipeline;
}

std::string megabytes(uint64_t bytes) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return b;
}

int recover_main(int argc, char** argv) {
  conbe::rt::CommandLine cli("conbe-record", "Rewrites a recording whose recorder died, with a summary");
  std::string input, output, compression = "zstd";
  cli.app().add_option("--recover", input, "the recording to recover")->required();
  cli.app().add_option("-o,--output", output, "where to write it (default: over FILE)");
  cli.app().add_option("--compression", compression, "zstd | lz4 | none")->check(CLI::IsMember({"zstd", "lz4", "none"}));
  if (const auto code = cli.parse(argc, argv)) return *code;
  conbe::mcap::WriterOptions options;
  options.compression = *conbe::mcap::parse_compression(compression);
  options.library = "conbe-record " + conbe::rt::version_string();
  try {
    const auto r = conbe::mcap::recover(input, output.empty() ? input : output, options);
    std::cout << "recovered " << r.messages << " messages in " << r.chunks << " chunks (" << r.kept_input_bytes << " of "
              << r.input_bytes << " bytes)" << " to " << (output.empty() ? input : output) << "\n";
    if (r.stopped_at) std::cout << "lost after: " << *r.stopped_at << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "conbe-record: cannot recover " << input << ": " << e.what() << "\n";
    return 1;
  }
}

struct Recorder {
  conbe::rt::Node* node = nullptr;
  std::unique_ptr<conbe::record::Recording> recording;
  conbe::rt::TopicFilter filter{{}};
  std::set<std::string> subscribed;       // DDS topics
  std::set<std::string> refused;          // topics without a schema (warned once)
  bool progress_tty = false;
  std::chrono::steady_clock::duration log_period{};  // without a terminal: the line in the log this often
  std::chrono::steady_clock::time_point last_logged = std::chrono::steady_clock::now();
  uint64_t last_dropped = 0;
  std::string output;

  void discover() {
    const auto endpoints = node->endpoints();
    for (const auto& e : endpoints) {
      if (!e.is_publisher || subscribed.count(e.topic)) continue;
      const std::string topic = conbe::rt::ros_topic_of(e.topic);
      if (topic.empty() || !filter.matches(topic)) continue;
      const conbe::rt::Schema* schema = conbe::rt::find_schema(e.type_name);
      if (!schema) {
        if (refused.insert(e.topic).second)
          node->log().warn("not recording ", topic, ": its type ", e.type_name, " has no schema in the registry");
        continue;
      }
      subscribed.insert(e.topic);
      const uint16_t channel = recording->add_channel(topic, schema->ros_name, schema->text, {{"offered_qos_profiles", offered_qos(e)}});
      const bool stamped = conbe::record::starts_with_stamp(schema->ros_name, schema->text);
      auto* rec = recording.get();
      node->subscribe_raw(e.topic, e.type_name, reader_qos(endpoints, e.topic),
                          [rec, channel, stamped](const conbe::rt::RawMessage& m) {
                            const uint64_t log_ns = now_ns();  // receive time: MCAP's log_time
                            const auto stamp = stamped ? conbe::record::leading_stamp_ns(m.cdr) : std::nullopt;
                            rec->offer(channel, log_ns, stamp.value_or(log_ns), m.cdr);
                          });
      node->log().info("recording ", topic, " (", schema->ros_name, ")");
    }
  }

  void report(bool final_line) {
    const auto p = recording->progress();
    const std::string line = "recording " + output + ": " + std::to_string(p.messages) + " messages, " +
                             megabytes(p.message_bytes) + " (file " + megabytes(p.file_bytes) + "), " +
                             std::to_string(p.channels) + " topics, " + std::to_string(p.dropped) + " dropped";
    if (progress_tty && !final_line) {
      std::cerr << "\r" << line << "   " << std::flush;
    } else if (!final_line && log_period.count() > 0 && std::chrono::steady_clock::now() - last_logged >= log_period) {
      last_logged = std::chrono::steady_clock::now();
      node->log().info(line);
    } else if (final_line) {
      if (progress_tty) std::cerr << "\n";
      node->log().info(line);
    }
    if (p.dropped > last_dropped) {
      node->log().warn(p.dropped - last_dropped, " messages dropped: the writer does not keep up (queue_mb)");
      last_dropped = p.dropped;
    }
  }
};

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes_any("*", "every topic (or --topics) that discovery shows")};
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--recover") == 0 || std::strncmp(argv[i], "--recover=", 10) == 0) return recover_main(argc, argv);

  conbe::rt::Parameters params;
  params.text("output", std::string(""), "the MCAP file (default: conbe_YYYYmmdd_HHMMSS.mcap here)")
      .texts("topics", std::vector<std::string>{}, "ROS topic patterns to record (shell wildcards; default: all)")
      .choice("compression", "zstd", {"zstd", "lz4", "none"}, "chunk compression")
      .integer("zstd_level", 1, 1, 19, "", "zstd level: 1 is fast enough for both cameras")
      .number("chunk_mb", 4.0, 0.01, 512.0, "MB", "uncompressed chunk size")
      .number("chunk_interval_s", 1.0, 0.05, 60.0, "s", "a chunk is written at least this often: what a SIGKILL can lose")
      .number("queue_mb", 256.0, 1.0, 16384.0, "MB", "messages waiting for the disk; beyond it they are dropped and counted")
      .text("launch_file", std::string(""), "the launch file that runs (stored with each component's parameters)")
      .number("discovery_period_s", 0.2, 0.01, 10.0, "s", "how often new topics are looked for")
      .flag("progress", true, "a progress line on stderr when it is a terminal")
      .number("progress_period_s", 10.0, 0.0, 3600.0, "s", "without a terminal, the progress line in the log this often (0: never)");
  std::string output_flag;
  std::vector<std::string> topics_flag;
  std::string recover_flag;
  auto options = conbe::rt::NodeOptions::described("Records every topic (or --topics) to an MCAP file, as ros2 bag record does");
  options.heartbeat = false;  // the heartbeat decodes diagnostics; the recorder takes them as bytes
  options.interface = declared_topics();
  // Announced: a replay (or any component that waits for its pairs) holds its first frame until our
  // readers of its topics matched its writers, so that a recording started first misses none.
  options.records = [&](const conbe::rt::Parameters& p) {
    return conbe::rt::TopicFilter(!topics_flag.empty() ? topics_flag : p.get_strings("topics"));
  };
  // Outside lockstep's window: a descheduled recorder must not lose what comes meanwhile.
  options.deep_receive_buffers = true;
  options.command_line = [&](CLI::App& app) {
    app.add_option("-o,--output", output_flag, "the MCAP file (overrides output)");
    app.add_option("--topics", topics_flag, "ROS topic patterns (overrides topics): /conbe/emotion '/conbe/features/*'");
    app.add_option("--recover", recover_flag, "rewrite FILE, a recording whose recorder died, with a summary (no DDS)");
  };
  return conbe::rt::run_component("record", params, argc, argv, [&](conbe::rt::Node& node) {
    const auto& p = node.params();
    auto r = std::make_shared<Recorder>();
    r->node = &node;
    r->output = !output_flag.empty() ? output_flag : !p.get_string("output").empty() ? p.get_string("output") : default_output();
    r->filter = options.records(p);
    r->progress_tty = p.get_bool("progress") && isatty(STDERR_FILENO);
    if (p.get_bool("progress"))
      r->log_period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(p.get_double("progress_period_s")));
    conbe::record::RecordingOptions ro;
    ro.writer.compression = *conbe::mcap::parse_compression(p.get_string("compression"));
    ro.writer.zstd_level = static_cast<int>(p.get_int("zstd_level"));
    ro.writer.chunk_size_bytes = static_cast<uint64_t>(p.get_double("chunk_mb") * 1e6);
    ro.writer.library = "conbe-record " + conbe::rt::version_string();
    ro.queue_bytes = static_cast<uint64_t>(p.get_double("queue_mb") * 1e6);
    ro.chunk_interval = std::chrono::milliseconds(static_cast<int64_t>(p.get_double("chunk_interval_s") * 1000));
    const auto launch = conbe::record::launch_metadata(p.get_path("launch_file"));
    r->recording = std::make_unique<conbe::record::Recording>(r->output, ro);
    r->recording->add_metadata(conbe::record::run_metadata(conbe::rt::version_string(), now_ns()));
    for (const auto& m : launch) r->recording->add_metadata(m);
    node.log().info("recording to ", r->output, " (", p.get_string("compression"), ")");

    r->discover();
    // At once on a change of the graph: a replay holds its first frame until our readers of its
    // topics matched (NodeOptions::records), and the sooner they exist the sooner it plays. The
    // period stays as a backstop.
    node.on_graph_change([r] { r->discover(); });
    node.every(std::chrono::milliseconds(static_cast<int64_t>(p.get_double("discovery_period_s") * 1000)), [r] { r->discover(); });
    node.every(std::chrono::seconds(1), [r] { r->report(false); });
    // The summary is written as spin() returns (or before a forced exit), whatever DDS does after.
    node.on_stop([r] {
      try {
        r->recording->finish();
        r->report(true);
      } catch (const std::exception& e) {
        r->node->log().error(e.what());
      }
    });
  }, options);
}
