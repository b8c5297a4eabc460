// conbe-report: runs the chain replay -> dopamine -> motivation -> cognition -> emotion -> behavior
// on a dataset in lockstep with conbe-launch and a shipped launch file (bringup/expression.yaml),
// records what every stage published for every frame (joined exactly on the frame sequence number)
// and writes
//   <output_dir>/timeline.csv   one row per frame (timeline_csv.hpp)
//   <output_dir>/timeline.png   the picture of Figs. 4-37 / 4-42 (timeline_plot.hpp)
//   <output_dir>/logs/launch.log  the launcher's output: every component's lines, prefixed by its name
// and prints a summary (frames, frames per second of the chain, switches per minute, shares per
// phase). mode:=direct runs emotion and behavior "without Markov model" (Verifications I, II).
// The wall clock is used only to pace and time the run, never in a computation of the chain.
#include "conbe/process/child.hpp"
#include "conbe/dataset/ground_truth.hpp"
#include "conbe/report/timeline_assembler.hpp"
#include "conbe/report/timeline_csv.hpp"
#include "conbe/report/timeline_plot.hpp"
#include "conbe/report/timeline_stats.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

namespace {

namespace fs = std::filesystem;
namespace rep = conbe::report;
using Clock = std::chrono::steady_clock;

struct ReportRun {
  conbe::rt::Node* node = nullptr;
  rep::TimelineAssembler assembler;
  std::vector<rep::TimelineRow> rows;
  std::map<uint64_t, std::string> phases;  // ground truth of the lockstep camera, by seq
  std::optional<conbe::process::Child> launch;  // conbe-launch running the chain
  fs::path output_dir;
  std::string title;
  int plot_width_px = 1400;
  std::optional<Clock::time_point> first_message;
  Clock::time_point last_message;
  std::optional<Clock::time_point> chain_done;  // when the launch ended (replay's end ends it)
  Clock::time_point deadline;
  bool finished = false;

  void touched() {
    last_message = Clock::now();
    if (!first_message) first_message = last_message;
  }

  [[nodiscard]] fs::path launch_log() const { return output_dir / "logs" / "launch.log"; }

  /// The launcher's error lines (which component failed, and how), for the one line of our own.
  [[nodiscard]] std::string launch_errors() const {
    std::ifstream in(launch_log());
    std::string out;
    for (std::string line; std::getline(in, line);)
      if (line.find("[launch] ERROR") != std::string::npos) out += "\n  " + line;
    return out;
  }

  void collect() {
    for (auto& r : assembler.take_complete()) {
      if (auto it = phases.find(r.seq); it != phases.end()) r.phase = it->second;
      rows.push_back(std::move(r));
    }
  }

  void tick() {
    if (finished) return;
    collect();
    const auto now = Clock::now();
    if (!chain_done) {
      if (const auto status = launch->poll()) {
        chain_done = now;
        if (!status->success()) {
          node->log().error("the chain failed: conbe-launch ", status->describe(), " (see ", launch_log().string(), ")",
                            launch_errors());
          finish(1);
          return;
        }
      }
    }
    if (chain_done && assembler.incomplete() == 0 && now - last_message > std::chrono::milliseconds(300)) {
      finish(0);
    } else if (chain_done && now - *chain_done > std::chrono::seconds(5)) {
      node->log().warn(assembler.incomplete(), " frames never got all five stages; writing what there is");
      finish(0);
    } else if (now > deadline) {
      node->log().error("timeout: the chain did not finish in time");
      finish(1);
    }
  }

  void finish(int code) {
    finished = true;
    // From the first stage's first message to the last message: the chain's own pace, without its
    // start-up (cognition's training, discovery) and shutdown.
    const double wall_s = first_message ? std::chrono::duration<double>(last_message - *first_message).count() : 0.0;
    // SIGTERM: the launcher stops the components in reverse order, each within its stop_timeout_s.
    if (launch) launch->stop(std::chrono::seconds(60));
    collect();
    std::ofstream csv(output_dir / "timeline.csv");
    rep::write_timeline_csv(csv, rows);
    csv.close();
    std::vector<std::string> written;
    if (csv) {
      written.push_back((output_dir / "timeline.csv").string());
    } else {
      node->log().error("cannot write ", (output_dir / "timeline.csv").string());
      code = 1;
    }
    const cv::Mat picture = rep::draw_timeline(rows, {plot_width_px, title});
    bool png_written = false;
    try {
      png_written = cv::imwrite((output_dir / "timeline.png").string(), picture);
    } catch (const cv::Exception& e) {  // OpenCV throws for some paths it cannot open, returns false for others
      node->log().error(e.what());
    }
    if (png_written) {
      written.push_back((output_dir / "timeline.png").string());
    } else {
      node->log().error("cannot write ", (output_dir / "timeline.png").string());
      code = 1;
    }

    std::ostringstream s;
    s << std::fixed << std::setprecision(3);
    s << "frames " << rows.size() << ", chain wall time " << wall_s << " s, chain " << (wall_s > 0 ? rows.size() / wall_s : 0.0)
      << " frames/s; emotion switches/min " << rep::emotion_switches_per_minute(rows) << ", behavior switches/min "
      << rep::behavior_switches_per_minute(rows);
    node->log().info(s.str());
    std::vector<std::string> phase_order;
    for (const auto& r : rows) {
      if (phase_order.empty() || phase_order.back() != r.phase) {
        bool seen = false;
        for (const auto& p : phase_order) seen = seen || p == r.phase;
        if (!seen) phase_order.push_back(r.phase);
      }
    }
    for (const auto& phase : phase_order) {
      const auto e = rep::emotion_shares(rows, rep::in_phase(phase));
      const auto b = rep::behavior_shares(rows, rep::in_phase(phase));
      std::ostringstream line;
      line << std::setprecision(2) << "phase '" << phase << "': emotions";
      for (std::size_t i = 0; i < e.size(); ++i) {
        if (e[i] > 0) line << " " << conbe::kEmotionNames[i] << "=" << e[i];
      }
      line << "; behaviors";
      for (std::size_t i = 0; i < b.size(); ++i) {
        if (b[i] > 0) line << " " << conbe::kBehaviorNames[i] << "=" << b[i];
      }
      node->log().info(line.str());
    }
    for (const auto& file : written) node->log().info("wrote ", file);
    node->shutdown(code);
  }
};

std::string self_dir() { return fs::read_symlink("/proc/self/exe").parent_path().string(); }

/// The ground-truth phase of each frame of `camera`. A missing truth.csv, or one without that camera's
/// rows, is an error unless `required` is false (a recording of a real camera has no ground truth):
/// without phases every per-phase share would be computed over nothing.
std::map<uint64_t, std::string> read_phases(const fs::path& dataset, const std::string& camera, bool required) {
  const fs::path dir = fs::is_directory(dataset) ? dataset : dataset.parent_path();
  const fs::path truth = dir / "truth.csv";
  std::map<uint64_t, std::string> out;
  if (!fs::exists(truth)) {
    if (!required) return out;
    throw conbe::rt::ConfigError("parameter 'dataset': " + truth.string() +
                                 " does not exist; the report labels each frame with its ground-truth phase (set "
                                 "ground_truth:=false for a recording without one)");
  }
  for (const auto& row : conbe::dataset::read_truth_csv(truth.string())) {
    if (row.camera == camera) out[row.seq] = row.phase;
  }
  if (out.empty() && required)
    throw conbe::rt::ConfigError(truth.string() + ": no row of camera '" + camera + "' (parameter 'lockstep_camera')");
  return out;
}

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes<Motivation>("motivation", Qos::Pipeline, "a timeline column"),
          conbe::rt::subscribes<Dopamine>("dopamine", Qos::Pipeline, "a timeline column"),
          conbe::rt::subscribes<Factors>("factors", Qos::Pipeline, "timeline columns"),
          conbe::rt::subscribes<EmotionState>("emotion", Qos::Pipeline, "timeline columns"),
          conbe::rt::subscribes<BehaviorState>("behavior", Qos::Pipeline, "timeline columns")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  params.text("dataset", std::string(""), "dataset folder or its manifest.yaml (docs/dataset.md); required")
      .text("output_dir", std::string("report"), "where timeline.csv, timeline.png and logs/ go")
      .choice("mode", "markov", {"markov", "direct"}, "markov | direct: emotion and behavior with or without the Markov models (§4.5)")
      .text("launch_file", std::string(CONBE_REPORT_LAUNCH_FILE), "the chain's launch file, run with conbe-launch")
      .text("bin_dir", std::string(""), "folder of conbe-launch and the conbe-* executables (empty: this one's)")
      .text("lockstep_camera", std::string("hand"), "the camera the chain's frames come from")
      .flag("ground_truth", true, "the dataset has truth.csv (its phases label the timeline); false: a recording without one")
      .integer("window", 1, 1, 31, "frames", "lockstep: frames in flight (replay's window); 1 keeps the keep-last-1 State writers lossless")
      .number("timeout_s", 900.0, 1.0, 86400.0, "s", "give up when the run takes longer")
      .number("graph_timeout_s", 120.0, 1.0, 3600.0, "s", "how long to wait for the chain to connect")
      .text("title", std::string(""), "title of the picture (empty: dataset and mode)")
      .integer("plot_width_px", 1400, 400, 10000, "px", "width of timeline.png")
      .texts("dopamine_overrides", std::vector<std::string>{}, "extra name:=value for conbe-dopamine")
      .texts("motivation_overrides", std::vector<std::string>{}, "extra name:=value for conbe-motivation")
      .texts("cognition_overrides", std::vector<std::string>{}, "extra name:=value for conbe-cognition")
      .texts("emotion_overrides", std::vector<std::string>{}, "extra name:=value for conbe-emotion")
      .texts("behavior_overrides", std::vector<std::string>{}, "extra name:=value for conbe-behavior")
      .texts("replay_overrides", std::vector<std::string>{}, "extra name:=value for conbe-replay");
  return conbe::rt::run_component("report", params, argc, argv, [](conbe::rt::Node& node) {
    const auto& p = node.params();
    auto run = std::make_shared<ReportRun>();
    run->node = &node;
    if (p.get_string("dataset").empty()) throw conbe::rt::ConfigError("parameter 'dataset': a dataset is needed");
    const fs::path dataset = fs::absolute(p.get_path("dataset"));
    if (!fs::exists(dataset)) throw conbe::rt::ConfigError("parameter 'dataset': no such file or folder: " + dataset.string());
    const std::string mode = p.get_string("mode");
    run->output_dir = fs::absolute(p.get_path("output_dir"));
    fs::create_directories(run->output_dir / "logs");
    run->title = p.get_string("title").empty() ? dataset.filename().string() + " (" + mode + ")" : p.get_string("title");
    run->plot_width_px = static_cast<int>(p.get_int("plot_width_px"));
    run->phases = read_phases(dataset, p.get_string("lockstep_camera"), p.get_bool("ground_truth"));
    const std::string bin_dir = p.get_string("bin_dir").empty() ? self_dir() : p.get_string("bin_dir");
    const std::string launch_file = fs::absolute(p.get_path("launch_file")).string();
    if (!fs::exists(launch_file)) throw conbe::rt::ConfigError("parameter 'launch_file': no such file: " + launch_file);

    using namespace conbe_msgs::msg;
    using conbe::rt::Qos;
    node.subscribe<Motivation>("motivation", Qos::Pipeline, [run](const Motivation& m) {
      run->assembler.add(m.frame().seq(), rep::MotivationPart{conbe::rt::to_seconds(m.frame().header().stamp()), m.value(), m.slope()});
      run->touched();
    });
    node.subscribe<Dopamine>("dopamine", Qos::Pipeline, [run](const Dopamine& m) {
      run->assembler.add(m.frame().seq(), rep::DopaminePart{m.positive(), m.negative(), m.total()});
      run->touched();
    });
    node.subscribe<Factors>("factors", Qos::Pipeline, [run](const Factors& m) {
      rep::FactorsPart part;
      for (std::size_t i = 0; i < part.affective.size(); ++i) part.affective[i] = m.affective()[i];
      for (std::size_t i = 0; i < part.behavioral.size(); ++i) part.behavioral[i] = m.behavioral()[i];
      run->assembler.add(m.frame().seq(), part);
      run->touched();
    });
    node.subscribe<EmotionState>("emotion", Qos::Pipeline, [run](const EmotionState& m) {
      rep::EmotionPart part;
      for (std::size_t i = 0; i < part.p.size(); ++i) part.p[i] = m.probabilities()[i];
      part.expressed = m.expressed();
      run->assembler.add(m.frame().seq(), part);
      run->touched();
    });
    node.subscribe<BehaviorState>("behavior", Qos::Pipeline, [run](const BehaviorState& m) {
      rep::BehaviorPart part;
      for (std::size_t i = 0; i < part.p.size(); ++i) part.p[i] = m.probabilities()[i];
      part.selected = m.selected();
      run->assembler.add(m.frame().seq(), part);
      run->touched();
    });

    // The launch file's argument mode:=..., then what goes to one component (NAME.key:=value).
    conbe::process::SpawnOptions launch;
    launch.argv = {bin_dir + "/conbe-launch", launch_file, "mode:=" + mode,
                   "replay.dataset:=" + dataset.string(),
                   "replay.lockstep_camera:=" + p.get_string("lockstep_camera"),
                   "replay.window:=" + std::to_string(p.get_int("window")),
                   "replay.wait_timeout_s:=" + std::to_string(p.get_double("graph_timeout_s"))};
    for (const char* component : {"dopamine", "motivation", "cognition", "emotion", "behavior", "replay"})
      for (const auto& o : p.get_strings(std::string(component) + "_overrides")) launch.argv.push_back(std::string(component) + "." + o);
    launch.output = conbe::process::Output::File;
    launch.output_file = run->launch_log().string();
    // When we die, however: SIGTERM, and the launcher stops the chain in order (no orphan is left).
    launch.parent_death_signal = SIGTERM;
    launch.own_process_group = true;  // a terminal's Ctrl-C reaches us; we stop the launcher
    launch.stop_grace = std::chrono::seconds(60);
    run->last_message = Clock::now();
    run->deadline = run->last_message + std::chrono::milliseconds(static_cast<int64_t>(p.get_double("timeout_s") * 1000));
    run->launch.emplace(std::move(launch));
    node.log().info("replaying ", dataset.string(), " in lockstep (", mode, ") with ", launch_file, " (log: ",
                    run->launch_log().string(), ")");
    node.every(std::chrono::milliseconds(20), [run] { run->tick(); });
    node.set_status(conbe::rt::Health::Ok, "running the chain");
  }, conbe::rt::with_interface(conbe::rt::NodeOptions::described(
         "Runs the chain replay -> ... -> behavior on a dataset in lockstep and writes the timeline (Figs. 4-37, 4-42)"),
     declared_topics()));
}
