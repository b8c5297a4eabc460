// conbe-replay: stands in for both cameras. Reads a dataset (docs/dataset.md), runs the vision library
// on every frame and publishes features/<camera> exactly as conbe-camera would (FrameRef: stamp =
// dataset time, seq = frame number, source_publish_time_ns = wall clock at publish).
// Or plays an MCAP recording (docs/recording.md), the bytes as they were recorded, paced by their log
// times: `--inputs FILE` only its input topics (`input_topics`: the cameras' features), so the robot's
// own chain recomputes everything else; `--all FILE` every recorded topic, like `ros2 bag play`.
//
// Modes: realtime, scaled (x speed), lockstep (as fast as the pipeline consumes; at most `window`
// frames in flight, counted against the last frame seen on the terminal topics, so the reliable
// keep-last-32 Pipeline QoS never overwrites one), step (one frame of the lockstep camera, with what
// comes before it, per line on stdin; stdin's end ends the replay). All pacing runs on the node's
// spin thread (a 1 ms timer plus the terminal subscriptions); a recording is read ahead by a thread
// of its own (RecordingPlayer).

#include "conbe/dataset/manifest.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/topic_graph.hpp"
#include "conbe/runtime/throttled_log.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/vision/image_msg.hpp"
#include "conbe/vision/opencv_threads.hpp"
#include "conbe/vision/vision_config_yaml.hpp"
#include "conbe/record/frame_stamp.hpp"
#include "conbe/runtime/schema_registry.hpp"
#include "dataset_player.hpp"
#include "lockstep_window.hpp"
#include "recording_player.hpp"
#include "replay_mode.hpp"
#include "stream_position.hpp"

#include <CLI/CLI.hpp>
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

namespace {

using conbe::replay::ReplayMode;
using Clock = std::chrono::steady_clock;

/// The QoS a recorded topic's publishers offered (rosbag2's offered_qos_profiles).
conbe::rt::Qos offered_qos(const std::string& profiles) {
  if (profiles.find("best_effort") != std::string::npos) return conbe::rt::Qos::Sensor;
  if (profiles.find("transient_local") != std::string::npos) return conbe::rt::Qos::State;
  return conbe::rt::Qos::Pipeline;
}

struct Replay {
  conbe::rt::Node* node = nullptr;
  std::unique_ptr<conbe::replay::DatasetPlayer> player;        // a dataset, or ...
  std::unique_ptr<conbe::replay::RecordingPlayer> recording;   // ... a recording
  std::vector<conbe::rt::Publisher<conbe_msgs::msg::Features>> publishers;  // per camera
  std::vector<conbe::rt::Publisher<sensor_msgs::msg::Image>> image_publishers;  // per camera, with publish_image
  int image_width = 160, image_height = 120;
  uint64_t image_every = 1;  // every Nth frame of a camera (by seq)
  std::vector<conbe::rt::RawPublisher> raw_publishers;  // per recorded topic played
  std::optional<std::size_t> lockstep_topic;              // the recorded topic of the lockstep camera
  bool first_lockstep_frame = true;
  uint64_t step_budget = 0;  // step mode: lockstep-camera frames the user asked for
  bool stdin_open = true;
  ReplayMode mode = ReplayMode::Realtime;
  double speed = 1.0;
  std::string lockstep_camera;  // frame_id of the frames the terminal topics carry
  std::optional<std::size_t> lockstep_index;
  conbe::replay::LockstepWindow window{8};
  bool has_terminal = false;
  Clock::time_point start;
  std::optional<int64_t> first_stamp_ns;
  Clock::time_point end_deadline;
  bool finished_publishing = false;
  double end_timeout_s = 10.0;
  uint64_t published = 0;
  bool progress = false;
  Clock::time_point last_progress;
  bool pumping = false;
  std::string dataset_name;
  std::unique_ptr<conbe::rt::ThrottledLog> skipped_log;  // one line per second per camera and kind, with counts
  std::string position_file;  // where the stream is (stream_position.hpp); empty: not kept
  conbe::replay::StreamPosition position;
  bool position_write_failed = false;

  void report_counts() {
    node->set_value("published_frames", static_cast<double>(published));
    if (!player) return;
    node->set_value("missing_frames", static_cast<double>(player->missing()));
    node->set_value("corrupt_frames", static_cast<double>(player->corrupt()));
    node->set_value("loops", static_cast<double>(player->loops()));
    if (player->missing() + player->corrupt() > 0) {
      std::ostringstream s;
      s << player->missing() << " missing and " << player->corrupt() << " corrupt frames skipped";
      node->set_status(conbe::rt::Health::Warn, s.str());
    }
  }

  void show_progress(bool force) {
    if (!progress) return;
    const auto now = Clock::now();
    if (!force && now - last_progress < std::chrono::milliseconds(250)) return;
    last_progress = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    const long total = player ? player->frames_per_pass() : static_cast<long>(recording->message_count());
    std::fprintf(stderr, "\r[replay] %llu", static_cast<unsigned long long>(published));
    if (total > 0) std::fprintf(stderr, "/%ld", total);
    if (player)
      std::fprintf(stderr, " frames  %.1f s  %.0f fps  missing %llu corrupt %llu   ", elapsed,
                   elapsed > 0 ? published / elapsed : 0.0, static_cast<unsigned long long>(player->missing()),
                   static_cast<unsigned long long>(player->corrupt()));
    else
      std::fprintf(stderr, " messages  %.1f s  %.0f /s   ", elapsed, elapsed > 0 ? published / elapsed : 0.0);
    if (force) std::fprintf(stderr, "\n");
  }

  /// Step mode: every line on stdin lets one more lockstep-camera frame go; its end ends the replay.
  void read_steps() {
    if (mode != ReplayMode::Step || !stdin_open) return;
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    while (::poll(&fd, 1, 0) > 0) {
      char buffer[256];
      const ssize_t n = ::read(STDIN_FILENO, buffer, sizeof buffer);
      if (n <= 0) {
        stdin_open = false;
        node->log().info("stdin closed: done stepping (", published, " published)");
        node->shutdown(0);
        return;
      }
      step_budget += static_cast<uint64_t>(std::count(buffer, buffer + n, '\n'));
    }
  }

  /// Real time and scaled: when the frame of `stamp_ns` goes (the first frame went at `start`).
  [[nodiscard]] Clock::time_point due(int64_t stamp_ns) const {
    return conbe::replay::due_time(start, *first_stamp_ns, stamp_ns, speed);
  }

  /// Whether an item may go now: its time on the `stamp_ns` axis (pacing), the lockstep window,
  /// the steps asked for. `lockstep_frame`: it is one of the lockstep camera's frames.
  bool may_go(int64_t stamp_ns, bool lockstep_frame) {
    if (!first_stamp_ns) first_stamp_ns = stamp_ns;
    switch (mode) {
      case ReplayMode::Realtime:
      case ReplayMode::Scaled: return Clock::now() >= due(stamp_ns);
      case ReplayMode::Lockstep: return window.open();
      case ReplayMode::Step: return !lockstep_frame || step_budget > 0;
    }
    return false;
  }

  // At most this many frames (or recorded messages) per turn of the spin thread. Readers are
  // drained between turns: a replay that fell behind its schedule (a loaded machine, where
  // decoding two cameras is slower than real time) once published its whole backlog in one turn,
  // and its terminal reader's keep-last history overwrote the frames coming out meanwhile (issue
  // 13: 8,222 of 68,152 motivation samples skipped over in a 40-minute soak). The next turn is 1 ms
  // later, so this bounds a catch-up at 8 frames per millisecond.
  static constexpr int kFramesPerTurn = 8;
  static constexpr int kMessagesPerTurn = 64;

  /// Publishes the frames that may go now, up to kFramesPerTurn. Runs on the spin thread only.
  void pump() {
    if (pumping || finished_publishing) return;
    pumping = true;
    read_steps();
    if (recording) {
      pump_recording();
      pumping = false;
      show_progress(false);
      finish_if_done();
      return;
    }
    for (int turn = 0; turn < kFramesPerTurn && node->ok(); ++turn) {
      const auto stamp = player->peek_stamp_ns();
      if (!stamp || (published == 0 && player->loops() > 0)) {
        if (published == 0) {
          // Not one frame could be played (docs/dataset.md: a dataset with no frame is an error).
          skipped_log->flush();
          node->log().error("dataset ", dataset_name, ": none of its frames could be played (",
                            player->missing(), " missing, ", player->corrupt(), " corrupt)");
          report_counts();
          finished_publishing = true;
          node->shutdown(1);
          break;
        }
        finished_publishing = true;
        end_deadline = Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(end_timeout_s * 1000));
        report_counts();
        break;
      }
      if (!may_go(*stamp, player->peek_camera() == lockstep_index)) break;
      auto frame = player->next();
      if (!frame) continue;
      if (frame->status != conbe::dataset::FrameStatus::Ok) {
        const std::string& camera = player->camera(frame->camera).name;
        const std::string kind = conbe::dataset::to_string(frame->status);
        skipped_log->warn(camera + kind, "camera " + camera + ": frame " + std::to_string(frame->seq) + " " + kind +
                                             " (" + frame->problem + "), skipped");
        report_counts();
        continue;
      }
      frame->features.frame().source_publish_time_ns(conbe::rt::wall_clock_ns());
      publishers[frame->camera].publish(frame->features);
      // The monitoring image as conbe-camera publishes it, decimated: a viewer wants a few a second.
      // Made only while someone reads it (the bridge now reads a channel only for a client).
      if (!image_publishers.empty() && frame->seq % image_every == 0 && image_publishers[frame->camera].matched_subscribers() > 0)
        image_publishers[frame->camera].publish(conbe::vision::monitoring_image(
            player->image(frame->camera), image_width, image_height, frame->features.frame().header()));
      ++published;
      if (!position_file.empty()) {
        position.stamp_ns = frame->stamp_ns;
        position.seq[player->camera(frame->camera).name] = frame->seq;
        if (!conbe::replay::write_stream_position(position_file, position) && !position_write_failed) {
          position_write_failed = true;
          node->log().error("cannot write the stream position to ", position_file, ": a restart would start the stream's time again");
        }
      }
      if (lockstep_index && frame->camera == *lockstep_index) {
        window.published(frame->seq);
        if (step_budget > 0) --step_budget;
      }
      if (published % 30 == 0) report_counts();
    }
    pumping = false;
    show_progress(false);
    finish_if_done();
  }

  /// The recording's messages that may go now, as recorded (paced by their log times).
  void pump_recording() {
    for (int turn = 0; turn < kMessagesPerTurn && node->ok(); ++turn) {
      if (recording->ended()) {
        finished_publishing = true;
        if (const auto error = recording->error()) {
          node->log().error(*error);
          node->shutdown(1);
          return;
        }
        end_deadline = Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(end_timeout_s * 1000));
        report_counts();
        return;
      }
      const auto* next = recording->peek();
      if (!next) return;  // still being read
      const bool lockstep_frame = lockstep_topic && next->topic == *lockstep_topic;
      if (!may_go(static_cast<int64_t>(next->log_time_ns), lockstep_frame)) return;
      auto m = recording->pop();
      std::optional<conbe::record::LeadingFrame> frame;
      if (lockstep_frame) {
        frame = conbe::record::leading_frame(m.data);
        if (frame && first_lockstep_frame) {
          lockstep_camera = frame->frame_id;  // the terminal topics carry its frames
          window.set_first_seq(frame->seq);
          first_lockstep_frame = false;
        }
      }
      raw_publishers[m.topic].publish(conbe::rt::RawMessage{std::move(m.data)});
      ++published;
      if (frame) window.published(frame->seq);
      if (lockstep_frame && step_budget > 0) --step_budget;
      if (published % 30 == 0) report_counts();
    }
  }

  void finish_if_done() {
    if (!finished_publishing || !node->ok()) return;
    const bool drained = !has_terminal || (!lockstep_index && !lockstep_topic) || window.drained();
    if (drained) {
      show_progress(true);
      skipped_log->flush();
      if (player)
        node->log().info("done: ", published, " frames published, ", player->missing(), " missing, ", player->corrupt(),
                         " corrupt");
      else
        node->log().info("done: ", published, " recorded messages published");
      node->shutdown(0);
    } else if (Clock::now() > end_deadline) {
      show_progress(true);
      node->log().error("the last frame never came out of the pipeline (last seen seq ",
                        window.last_out() ? std::to_string(*window.last_out()) : std::string("none"), ", published ",
                        window.last_published() ? std::to_string(*window.last_published()) : std::string("none"), ")");
      node->shutdown(1);
    }
  }
};

/// Real time and scaled, from a dataset: a turn of pump(), then the next one when the next frame is
/// due (or 1 ms later while behind the schedule, kFramesPerTurn). A 1 ms poll woke replay a
/// thousand times a second for the 60 frames it publishes.
void pace(const std::shared_ptr<Replay>& r) {
  r->pump();
  if (r->finished_publishing || !r->node->ok()) return;
  auto when = Clock::now() + std::chrono::milliseconds(1);
  if (const auto stamp = r->player->peek_stamp_ns(); stamp && r->first_stamp_ns) {
    if (const auto due = r->due(*stamp); due > Clock::now()) when = due;
  }
  r->node->at(when, [r] { pace(r); });
}

template <class T>
void subscribe_terminal(conbe::rt::Node& node, const std::string& topic, const std::shared_ptr<Replay>& r) {
  node.subscribe<T>(topic, conbe::rt::Qos::Pipeline, [r](const T& msg) {
    if (msg.frame().header().frame_id() != r->lockstep_camera) return;
    r->window.came_out(msg.frame().seq());
    r->pump();
    r->finish_if_done();
  });
}

/// Whether each writer has matched every subscriber of its topic that discovery shows.
bool writers_matched(const conbe::rt::Node& node, const std::vector<conbe::rt::Publisher<conbe_msgs::msg::Features>>& writers) {
  const auto endpoints = node.endpoints();
  for (const auto& w : writers) {
    int readers = 0;
    for (const auto& e : endpoints) readers += !e.is_publisher && e.topic == w.topic();
    if (w.matched_subscribers() < readers) return false;
  }
  return true;
}

/// The recording's topics to play: all, or the inputs; the writers for them.
std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out.empty() ? "(all)" : out;
}

/// `topics`: the patterns to play (PlayedRecording's; empty: every topic).
void open_recording(conbe::rt::Node& node, Replay& r, const std::string& file, bool all,
                    const std::vector<std::string>& topics, const std::string& lockstep_camera) {
  r.recording = std::make_unique<conbe::replay::RecordingPlayer>(file, topics);
  if (r.recording->topics().empty()) throw conbe::rt::ConfigError(file + ": no recorded topic matches " + join(topics));
  for (const auto& t : r.recording->topics()) {
    const conbe::rt::Schema* schema = conbe::rt::find_schema(t.schema_name);
    // A topic we cannot publish still takes its place (an index per topic), it is just never sent.
    if (!schema) node.log().warn("not playing ", t.topic, ": ", t.schema_name, " is not a conbe type");
    if (t.topic == "/diagnostics" && !all) throw conbe::rt::ConfigError("input_topics: /diagnostics is no input");
    r.raw_publishers.push_back(schema ? node.raw_publisher("rt" + t.topic, schema->dds_name, offered_qos(t.offered_qos))
                                      : conbe::rt::RawPublisher{});
    if (t.topic == "/conbe/features/" + lockstep_camera) r.lockstep_topic = r.raw_publishers.size() - 1;
  }
}

/// The recording replay plays (recording, --inputs or --all) and the patterns of its topics to play
/// (empty: every topic).
struct PlayedRecording {
  std::string file;
  std::vector<std::string> topics;
};
using RecordingChoice = std::function<std::optional<PlayedRecording>(const conbe::rt::Parameters&)>;

/// What replay publishes and subscribes (conbe/runtime/interface.hpp). {cameras}: the `cameras`
/// parameter, else the dataset's; {recorded}: the recording's topics it plays (none for a dataset).
conbe::rt::Interface declared_topics(const RecordingChoice& played, bool plays_all) {
  using conbe::rt::Qos;
  conbe::rt::Interface declared{
      conbe::rt::publishes<conbe_msgs::msg::Features>("features/{cameras}", Qos::Pipeline, "each camera's features (a dataset)"),
      conbe::rt::publishes<sensor_msgs::msg::Image>("image/{cameras}", Qos::Sensor, "a small image of the camera (publish_image)"),
      conbe::rt::publishes_any("{recorded}", "a recording's input topics (recording, --inputs; --all: every topic)"),
      conbe::rt::subscribes_any("{terminal_topics}", "the end of the chain: frames done (lockstep, the end of a run)")};
  // Which topic ends the chain is the launch file's choice (sim.yaml: motion/applied): any is granted.
  declared.placeholder("terminal_topics", [](const conbe::rt::Parameters& p) { return p.get_strings("terminal_topics"); },
                       {"/conbe/*"});
  declared.placeholder("cameras", [played](const conbe::rt::Parameters& p) {
    if (!p.get_strings("cameras").empty() || played(p) || p.get_string("dataset").empty()) return p.get_strings("cameras");
    std::vector<std::string> cameras;
    for (const auto& c : conbe::dataset::load_manifest(p.get_path("dataset")).cameras) cameras.push_back(c.name);
    return cameras;
  });
  // A recording's inputs are the cameras' features (what the policy grants; --all is not secured).
  declared.placeholder("recorded", [played](const conbe::rt::Parameters& p) {
    std::vector<std::string> topics;
    if (const auto r = played(p)) {
      constexpr uint64_t kListingReadAheadBytes = 1u << 20;  // 1 MiB: only the summary's channels are read
      const conbe::replay::RecordingPlayer recording(r->file, r->topics, kListingReadAheadBytes);
      for (const auto& t : recording.topics()) topics.push_back(t.topic);
    }
    return topics;
  }, {"features/*"});
  if (plays_all) declared.add(conbe::rt::publishes_any("*", "--all: every topic of the recording"));
  return declared;
}

/// graph_file: the topics one component of the launch publishes and another subscribes (ROS names).
std::vector<std::string> launch_graph_topics(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw conbe::rt::ConfigError("parameter 'graph_file': cannot read " + file);
  std::stringstream text;
  text << in.rdbuf();
  std::vector<std::string> topics;
  for (const auto& t : conbe::rt::connected_topics(conbe::rt::interfaces_from_json(text.str(), file)))
    topics.push_back(conbe::rt::ros_topic_name(t));
  return topics;
}

}  // namespace

int main(int argc, char** argv) {
  conbe::vision::run_opencv_on_calling_threads();
  conbe::rt::Parameters params;
  params.text("dataset", std::string(""), "dataset folder or its manifest.yaml (docs/dataset.md)")
      .text("recording", std::string(""),
            "an MCAP recording to play instead of the dataset (docs/recording.md; --inputs FILE / --all FILE)")
      .texts("input_topics", std::vector<std::string>{"features/*"},
             "a recording's input topics, played by --inputs (shell patterns; relative ones are under /conbe)")
      .choice("mode", "realtime", {"realtime", "scaled", "lockstep", "step"}, "realtime | scaled | lockstep | step")
      .number("speed", 10.0, 0.01, 1000.0, "x", "scaled mode: dataset seconds per wall second")
      .flag("loop", false, "start again at the end (stamps and seqs keep increasing; datasets only)")
      .texts("cameras", std::vector<std::string>{}, "cameras to publish (default: all of the dataset)")
      .text("vision_config", std::string(""), "vision.yaml (its vision: block); empty: thesis defaults")
      .texts("terminal_topics", std::vector<std::string>{"motivation"},
             "topics whose frames mark a frame as done (lockstep flow control, end of replay)")
      .text("lockstep_camera", std::string("hand"), "the camera whose frames the terminal topics carry (and step counts)")
      .integer("window", 8, 1, 31, "frames", "lockstep: frames in flight, below the Pipeline QoS depth (32)")
      .flag("wait_for_graph", true, "wait until features and terminal topics are connected, and every component discovery shows paired with us, before starting")
      .texts("graph_topics", std::vector<std::string>{},
             "more topics to wait for (a publisher and a subscriber each): the chain between features and the terminal; "
             "with --all, the played topics whose subscribers must be there before the first message")
      .text("graph_file", std::string(""),
            "the declared topics of the launch (conbe-launch writes ${run_dir}/graph.json): wait also for every topic "
            "one of its components publishes and another subscribes; empty: graph_topics only")
      .number("settle_s", 1.0, 0.0, 60.0, "s",
              "after discovery shows the graph, time for the other participants' endpoints to match each other "
              "(none once the pairing gate saw every endpoint pair on this host matched)")
      .number("wait_timeout_s", 20.0, 0.0, 600.0, "s", "how long to wait for the graph (lockstep fails after it)")
      .number("end_timeout_s", 10.0, 0.0, 600.0, "s", "how long to wait for the last frame to come out")
      .flag("progress", true, "a progress line on stderr when it is a terminal")
      .text("state_file", std::string(""),
            "the stream position (last stamp and seqs), written after every frame; a replay that finds it at "
            "start continues the stream's time after it (sim.yaml: ${run_dir}/replay_position.yaml); empty: none")
      .flag("publish_image", false, "also publish a small image on image/<camera> (Sensor QoS) as conbe-camera does, for monitoring")
      .integer("image_width", 160, 16, 1920, "px", "monitoring image width")
      .integer("image_height", 120, 16, 1080, "px", "monitoring image height")
      .integer("image_every", 1, 1, 1000, "frames", "publish the monitoring image of every Nth frame of a camera (3: 10 of 30 fps)")
      .choice("decode", "full", {"full", "reduced"},
              "full: each frame decoded whole, then resized bicubically (the thesis's path); reduced: JPEG frames "
              "decoded at 1/2, 1/4 or 1/8, the least still the working size (faster, features differ slightly; "
              "docs/performance.md)")
      .integer("read_ahead", 2, 0, 8, "frames",
               "frames each camera decodes ahead on a thread of its own, below the chain's priority (nice +5) and, "
               "paced, a third of a frame period after a frame is taken; 0: each frame decoded on the spin thread "
               "when due (the same frames either way)")
      .integer("max_image_pixels", conbe::vision::kDefaultMaxImagePixels, 1, int64_t{1} << 31, "px",
               "a frame whose file announces more pixels is corrupt and not decoded");
  std::string position_file;  // removed after a clean end: only a crash leaves it for the restart
  std::string inputs_file, all_file;
  std::vector<std::string> topics_flag;
  auto options = conbe::rt::NodeOptions::described(
      "Stands in for both cameras: plays a dataset (docs/dataset.md) as features/{head,hand}, or a recording's inputs "
      "(--inputs) or all its topics (--all; docs/recording.md)");
  // --all plays the recorded /diagnostics as bytes; one process uses a type either so or decoded (the heartbeat).
  bool plays_all = false;
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--all") == 0 || std::strncmp(argv[i], "--all=", 6) == 0) plays_all = true;
  options.heartbeat = !plays_all;
  // No frame into a pair of components that never paired, wherever it is (pairing_gate.hpp); --all
  // plays a recorded run's /diagnostics, and has no chain to protect.
  options.gates_pairing = !plays_all;
  // Read once the command line is parsed (the flags are set) and the parameters loaded.
  const RecordingChoice played_recording = [&](const conbe::rt::Parameters& p) -> std::optional<PlayedRecording> {
    if (!all_file.empty()) return PlayedRecording{all_file, topics_flag};
    if (!inputs_file.empty()) return PlayedRecording{inputs_file, topics_flag.empty() ? p.get_strings("input_topics") : topics_flag};
    if (p.get_string("recording").empty()) return std::nullopt;
    return PlayedRecording{p.get_path("recording"),
                           topics_flag.empty() ? p.get_strings("input_topics") : topics_flag};
  };
  options.interface = declared_topics(played_recording, plays_all);
  options.command_line = [&](CLI::App& app) {
    auto* in = app.add_option("--inputs", inputs_file, "play the recording's input topics (input_topics) into the robot's chain")
                   ->type_name("FILE");
    app.add_option("--all", all_file, "play every topic of the recording as it was (like ros2 bag play)")
        ->type_name("FILE")
        ->excludes(in);
    app.add_option("--topics", topics_flag, "only these recorded topics (shell patterns; with --inputs: instead of input_topics)");
  };
  const int code = conbe::rt::run_component("replay", params, argc, argv, [&](conbe::rt::Node& node) {
    bool continuing = false;  // a restart of a stream (its state file was there)
    const auto& p = node.params();
    auto r = std::make_shared<Replay>();
    r->node = &node;
    r->mode = conbe::replay::parse_mode(p.get_string("mode")).value();  // a choice, checked at load
    r->speed = r->mode == ReplayMode::Scaled ? p.get_double("speed") : 1.0;
    r->end_timeout_s = p.get_double("end_timeout_s");
    r->window = conbe::replay::LockstepWindow(static_cast<uint64_t>(p.get_int("window")));
    r->progress = p.get_bool("progress") && isatty(STDERR_FILENO);
    const bool all = !all_file.empty();
    const auto played = played_recording(p);
    std::vector<std::string> graph;

    if (played) {
      const std::string& file = played->file;
      if (p.get_bool("loop")) throw conbe::rt::ConfigError("parameter 'loop': a recording plays once");
      if (all && r->mode == ReplayMode::Lockstep)
        throw conbe::rt::ConfigError("mode lockstep: --all plays every topic, nothing recomputes them (use --inputs)");
      open_recording(node, *r, file, all, played->topics, p.get_string("lockstep_camera"));
      r->dataset_name = file;
      if (r->lockstep_topic && !all) graph.push_back("features/" + p.get_string("lockstep_camera"));
      if (r->mode == ReplayMode::Lockstep && !r->lockstep_topic)
        throw conbe::rt::ConfigError("lockstep: the recording's input topics have no features/" + p.get_string("lockstep_camera"));
    } else {
      if (p.get_string("dataset").empty()) throw conbe::rt::ConfigError("parameter 'dataset': a dataset (or a recording) is needed");
      const auto manifest = conbe::dataset::load_manifest(p.get_path("dataset"));
      const auto vision = conbe::vision::load_vision_config_file(p.get_path("vision_config"));
      r->player = std::make_unique<conbe::replay::DatasetPlayer>(
          manifest, p.get_strings("cameras"), vision, p.get_bool("loop"), p.get_int("max_image_pixels"),
          conbe::vision::parse_frame_decode(p.get_string("decode")).value(),  // a choice, checked at load
          static_cast<std::size_t>(p.get_int("read_ahead")),
          r->mode == ReplayMode::Realtime || r->mode == ReplayMode::Scaled ? r->speed : 0.0);
      for (std::size_t i = 0; i < r->player->camera_count(); ++i)
        node.log().info("camera ", r->player->camera(i).name, ": frames decoded ", r->player->decoding(i));
      r->dataset_name = "'" + manifest.name + "' (" + manifest.folder + ")";
      if (const std::string f = p.get_path("state_file"); !f.empty()) {
        r->position_file = f;
        position_file = r->position_file;
        // A restart (the launcher's, after a crash): the stream's time goes on, it does not start again.
        if (const auto last = conbe::replay::read_stream_position(r->position_file)) {
          continuing = true;
          r->player->continue_after(last->stamp_ns, last->seq);
          r->position = *last;
          std::ostringstream seqs;
          for (const auto& [camera, seq] : last->seq) seqs << " " << camera << " " << seq;
          node.log().info("continuing the stream of ", r->position_file, " after stamp ", last->stamp_ns, " ns (last seq",
                          seqs.str(), ")");
        }
      }
      for (std::size_t i = 0; i < r->player->camera_count(); ++i) {
        const auto& c = r->player->camera(i);
        r->publishers.push_back(node.publisher<conbe_msgs::msg::Features>("features/" + c.name, conbe::rt::Qos::Pipeline));
        if (p.get_bool("publish_image"))
          r->image_publishers.push_back(node.publisher<sensor_msgs::msg::Image>("image/" + c.name, conbe::rt::Qos::Sensor));
        if (c.name == p.get_string("lockstep_camera")) {
          r->lockstep_index = i;
          r->lockstep_camera = c.frame_id;
          graph.push_back("features/" + c.name);
        }
      }
    }
    r->skipped_log = std::make_unique<conbe::rt::ThrottledLog>(node.log());

    r->image_width = static_cast<int>(p.get_int("image_width"));
    r->image_height = static_cast<int>(p.get_int("image_height"));
    r->image_every = static_cast<uint64_t>(p.get_int("image_every"));
    const std::map<std::string, std::function<void(const std::string&)>> terminal_types = {
        {"motivation", [&](const std::string& t) { subscribe_terminal<conbe_msgs::msg::Motivation>(node, t, r); }},
        {"dopamine", [&](const std::string& t) { subscribe_terminal<conbe_msgs::msg::Dopamine>(node, t, r); }},
        {"factors", [&](const std::string& t) { subscribe_terminal<conbe_msgs::msg::Factors>(node, t, r); }},
        {"emotion", [&](const std::string& t) { subscribe_terminal<conbe_msgs::msg::EmotionState>(node, t, r); }},
        {"behavior", [&](const std::string& t) { subscribe_terminal<conbe_msgs::msg::BehaviorState>(node, t, r); }},
        {"applied", [&](const std::string& t) { subscribe_terminal<conbe_msgs::msg::MotionApplied>(node, t, r); }},
    };
    // --all plays the chain's topics itself: nothing to wait for, no frame comes out.
    for (const auto& topic : all ? std::vector<std::string>{} : p.get_strings("terminal_topics")) {
      const auto base = topic.substr(topic.find_last_of('/') + 1);
      const auto it = terminal_types.find(base);
      if (it == terminal_types.end())
        throw conbe::rt::ConfigError("parameter 'terminal_topics': '" + topic +
                                     "' is not a topic that carries frames (motivation, dopamine, factors, emotion, behavior, motion/applied)");
      it->second(topic);
      graph.push_back(topic);
      r->has_terminal = true;
    }
    if (r->mode == ReplayMode::Lockstep && (!r->has_terminal || (!r->lockstep_index && !r->lockstep_topic)))
      throw conbe::rt::ConfigError("lockstep needs terminal_topics and a lockstep_camera that the dataset has");
    if (r->recording) r->has_terminal = r->has_terminal && r->lockstep_topic.has_value();

    for (const auto& topic : p.get_strings("graph_topics")) graph.push_back(topic);
    if (!all) {
      if (const std::string f = p.get_string("graph_file"); !f.empty())
        for (const auto& topic : launch_graph_topics(p.get_path("graph_file")))
          if (std::find(graph.begin(), graph.end(), topic) == graph.end()) graph.push_back(topic);
    }
    bool every_pair_matched = false;  // the pairing gate passed (Node::wait_until_paired)
    if (p.get_bool("wait_for_graph")) {
      const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(p.get_double("wait_timeout_s") * 1000));
      if (!graph.empty()) {
        node.log().info("waiting for the pipeline (", graph.size(), " topics)");
        if (!node.wait_for_topics(graph, timeout)) {
          if (r->mode == ReplayMode::Lockstep) throw std::runtime_error("the pipeline is not connected (wait_timeout_s passed): lockstep cannot run");
          node.log().warn("the pipeline is not connected yet; playing anyway");
        }
      }
      // A component that discovery shows but that never paired with us, or with another component
      // (Fast DDS left the pair's discovery stalled), would miss every frame: none is played until
      // every pair on this host paired. A stall gets one side restarted meanwhile
      // (components/runtime/src/pairing_watch.hpp, pairing_gate.hpp).
      const bool paired = node.wait_until_paired(timeout);
      if (!paired && node.ok()) node.log().warn("a pair of components discovery shows has not paired yet; playing anyway");
      every_pair_matched = paired && node.gates_every_pair();
      if (!node.ok()) return;
    }
    // Discovery shows endpoints before the other participants have matched them to each other (and
    // to our writers): a frame sent in that moment would be lost, and lockstep would wait for it forever.
    // The pairing gate has seen every endpoint pair on this host matched (each component's heartbeat
    // says so): nothing to wait for then (it was 1 s of every launch's start, issue 18).
    // A restart continuing the stream: the others have been running and matching each other all
    // along, only our writers are new; they go as soon as they matched every subscriber discovery
    // shows on their topics (at most settle_s). Issue 13: a restarted replay's robot resumed 2.8-3.8 s
    // after its kill, 1 s of it this settle.
    const auto settle = std::chrono::duration<double>(p.get_double("settle_s"));
    if (continuing) {
      const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(settle);
      while (!writers_matched(node, r->publishers) && Clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    } else if ((!graph.empty() || all) && !every_pair_matched) {
      std::this_thread::sleep_for(settle);
    }
    node.log().info("playing ", r->dataset_name, " (",
                    r->player ? std::to_string(r->player->camera_count()) + " cameras"
                              : std::to_string(r->recording->topics().size()) + (all ? " topics, all" : " input topics"),
                    ") in ", p.get_string("mode"), r->mode == ReplayMode::Scaled ? " x" + std::to_string(r->speed) : std::string(""));
    r->start = Clock::now();
    r->last_progress = r->start;
    node.set_status(conbe::rt::Health::Ok, "playing");
    if (r->player && (r->mode == ReplayMode::Realtime || r->mode == ReplayMode::Scaled)) {
      node.at(Clock::now(), [r] { pace(r); });
      node.every(std::chrono::milliseconds(50), [r] { r->finish_if_done(); });  // the end's wait and its timeout
    } else {
      node.every(std::chrono::milliseconds(1), [r] { r->pump(); r->finish_if_done(); });
    }
  }, options);
  // The end of the dataset or an orderly stop (SIGINT/SIGTERM): the next replay is a new stream.
  if (code == 0 && !position_file.empty()) {
    std::error_code ignored;
    std::filesystem::remove(position_file, ignored);
  }
  return code;
}
