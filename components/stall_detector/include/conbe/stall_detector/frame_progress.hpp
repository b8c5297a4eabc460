#pragma once
// How far the camera frames get along the chain, from the FrameRef of what each stage publishes, and
// when they stop getting to its end (issue 13, a stall detector for whole-robot runs and tests).
//
// Topics are given in chain order (features/hand, dopamine, motivation, ..., behavior). A frame is
// identified by its camera (FrameRef frame_id) and seq; it "reached" a stage when that stage
// published something carrying it. Two rules, both over `stall_after_s` of the caller's clock
// (a monitor's wall clock: this decides nothing the robot computes):
//   - frames: frames of a camera keep entering the chain (entry topics) but no newer frame of that
//     camera reached a terminal topic for stall_after_s since the first one that entered after the
//     last one that did (cameras whose frames never reach the end, e.g. the head camera's with
//     behavior as the end, are not waited for once another camera's have);
//   - liveness: a live topic (one that publishes without new frames too, e.g. motion's resends)
//     published nothing for stall_after_s while frames kept entering.
// The report names, per camera whose frames reach the end, the newest frame seen on each stage and
// the last stage (up to the end of the chain) each of the most recent frames reached.

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace conbe::stall {

struct FrameProgressConfig {
  std::vector<std::string> chain;     // every watched frame topic, in chain order
  std::vector<std::string> entry;     // where frames enter (features/<camera>)
  std::vector<std::string> terminal;  // the end of the chain
  std::vector<std::string> live;      // topics that must keep publishing (not in `chain` necessarily)
  double stall_after_s = 10.0;
  std::size_t recent_frames = 6;      // per camera, in the report
};

struct TopicProgress {
  uint64_t count = 0;
  std::optional<uint64_t> seq;      // of the newest frame (largest seq) seen
  std::string frame_id;             // its camera
  int64_t stamp_ns = 0;             // its stamp
  double last_sample_s = 0.0;       // any sample
};

class FrameProgress {
 public:
  explicit FrameProgress(FrameProgressConfig config);

  /// A sample on `topic` carrying frame (frame_id, seq, stamp_ns), received at now_s.
  void on_frame(const std::string& topic, const std::string& frame_id, uint64_t seq, int64_t stamp_ns, double now_s);
  /// A sample on a live topic that carries no frame (or whose frame does not matter).
  void on_sample(const std::string& topic, double now_s);
  /// The stall report (one line) once a rule is broken; nullopt while frames flow.
  [[nodiscard]] std::optional<std::string> check(double now_s) const;
  /// How long the frames rule has been counting towards a stall: frames of a camera entered and no
  /// newer one reached the end for this long (the longest over the cameras the rule weighs);
  /// nullopt while none waits.
  [[nodiscard]] std::optional<double> behind_for_s(double now_s) const;
  /// topic=count:seq:stamp_ns for every watched topic, in order (for logs and tests).
  [[nodiscard]] std::string progress_line() const;
  [[nodiscard]] const std::map<std::string, TopicProgress>& topics() const { return topics_; }

 private:
  [[nodiscard]] std::string report(const std::string& why) const;
  /// The camera the frames rule has been counting for longest, and since when.
  [[nodiscard]] std::optional<std::pair<std::string, double>> longest_behind() const;
  [[nodiscard]] bool is_entry(const std::string& topic) const;
  [[nodiscard]] bool is_terminal(const std::string& topic) const;
  FrameProgressConfig config_;
  std::map<std::string, TopicProgress> topics_;
  std::map<std::string, std::size_t> stage_index_;  // topic -> position in chain
  std::size_t path_end_ = 0;                         // the last terminal topic's position
  // Per camera, the most recent entered frames and the furthest stage each reached.
  struct Recent {
    uint64_t seq;
    std::size_t stage;
  };
  std::map<std::string, std::deque<Recent>> recent_;
  std::map<std::string, uint64_t> newest_terminal_seq_;  // per camera
  std::map<std::string, double> last_terminal_s_;           // per camera
  // Per camera, when its first frame entered since its newest frame reached the end. Only cameras
  // whose frames do reach the end count (the head camera's frames stop at motion), unless none has yet.
  std::map<std::string, double> first_entry_since_terminal_s_;
  std::optional<double> last_entry_s_;
};

}  // namespace conbe::stall
