// conbe-stall-detector: watches the frames on the chain's topics (FrameRef of every sample) and fails
// the run at once when they stop reaching the end of the chain (frame_progress.hpp), naming the last
// stage each frame reached. In bringup/sim.yaml (restart: never), so a whole-robot run or test that
// stalls ends with exit code 1 and the stall line instead of hanging. The clock it reads (steady)
// only decides when to give up; it computes nothing the robot uses.
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/time.hpp"
#include "conbe/stall_detector/frame_progress.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
namespace rt = conbe::rt;

struct Detector {
  explicit Detector(conbe::stall::FrameProgressConfig c) : progress(std::move(c)) {}
  conbe::stall::FrameProgress progress;
  // The stages between the entry and the end, read only while frames are behind (see main).
  std::vector<std::string> between;
  std::vector<rt::Subscription> between_subscriptions;
  Clock::time_point start = Clock::now();
  bool stalled = false;
  std::optional<double> holding_since_s;  // a stall held while a pair of components is not paired
  [[nodiscard]] double now_s() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
};

template <class T> rt::Subscription watch_frames(rt::Node& node, const std::string& topic, const std::shared_ptr<Detector>& d) {
  return node.subscribe<T>(topic, rt::Qos::Pipeline, [d, topic](const T& m) {
    d->progress.on_frame(topic, m.frame().header().frame_id(), m.frame().seq(), rt::to_ns(m.frame().header().stamp()),
                         d->now_s());
  });
}

rt::Subscription watch_eyes_image(rt::Node& node, const std::string& topic, const std::shared_ptr<Detector>& d) {
  // The eyes' image carries the stamp of the emotion it shows: a stamp, no frame.
  return node.subscribe<sensor_msgs::msg::Image>(topic, rt::Qos::Sensor, [d, topic](const sensor_msgs::msg::Image& m) {
    d->progress.on_frame(topic, m.header().frame_id(), 0, rt::to_ns(m.header().stamp()), d->now_s());
  });
}

using Watch = rt::Subscription (*)(rt::Node&, const std::string&, const std::shared_ptr<Detector>&);

/// How to read a watched topic, by the last part of its name; ConfigError for one it does not know.
Watch watcher_for(const std::string& topic) {
  using namespace conbe_msgs::msg;
  const std::string base = topic.substr(topic.find_last_of('/') + 1);
  if (topic.rfind("joint_targets/", 0) == 0) return watch_frames<JointTargets>;
  if (base == "head" || base == "hand") return watch_frames<Features>;
  if (base == "dopamine") return watch_frames<Dopamine>;
  if (base == "motivation") return watch_frames<Motivation>;
  if (base == "factors") return watch_frames<Factors>;
  if (base == "emotion") return watch_frames<EmotionState>;
  if (base == "behavior") return watch_frames<BehaviorState>;
  if (base == "image") return watch_eyes_image;
  throw rt::ConfigError("parameter 'chain'/'live_topics': '" + topic +
                        "' is not a topic the detector knows (features/*, dopamine, motivation, factors, emotion, "
                        "behavior, joint_targets/*, eyes/image)");
}

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes_any("{chain}", "the frame topics it watches (each with its own type)"),
          conbe::rt::subscribes_any("{live_topics}", "topics that must keep publishing")};
}

conbe::rt::NodeOptions stall_detector_options() {
  auto options = conbe::rt::with_interface(conbe::rt::NodeOptions::described(
      "Fails the run when frames stop reaching the end of the chain, naming the last stage each frame reached"),
      declared_topics());
  options.gates_pairing = true;  // Node::unpaired_pair: a stall at an unpaired pair is held while it heals
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  rt::Parameters params;
  params
      .texts("chain",
             std::vector<std::string>{"features/head", "features/hand", "dopamine", "motivation", "factors", "emotion",
                                      "behavior", "joint_targets/arm", "joint_targets/head"},
             "the frame topics in chain order")
      .texts("entry_topics", std::vector<std::string>{"features/head", "features/hand"}, "where frames enter the chain")
      .texts("terminal_topics", std::vector<std::string>{"behavior"},
             "the end of the chain: a new frame must reach one of them within stall_after_s")
      .texts("live_topics", std::vector<std::string>{"joint_targets/arm", "joint_targets/head"},
             "topics that must publish something (resends count) within stall_after_s while frames enter; "
             "eyes/image is allowed too")
      .number("stall_after_s", 10.0, 0.1, 3600.0, "s", "how long frames may not get through before the run fails")
      .flag("watch_stages_always", false,
            "read the stages between entry and end all the time; by default only once frames have not got through "
            "for half of stall_after_s (what the report names is the same: the frames that are stuck)")
      .number("report_period_s", 0.0, 0.0, 3600.0, "s", "a progress line (topic=count:seq:stamp_ns) this often; 0: none")
      .number("pairing_hold_s", 50.0, 0.0, 3600.0, "s",
              "a stall while a pair of components on this host has not paired (the pairing watch restarts one side "
              "of it: twice its 20 s secured timeout and a restart) fails the run only after this much longer");
  return rt::run_component("stall_detector", params, argc, argv, [](rt::Node& node) {
    const auto& p = node.params();
    conbe::stall::FrameProgressConfig c;
    c.chain = p.get_strings("chain");
    c.entry = p.get_strings("entry_topics");
    c.terminal = p.get_strings("terminal_topics");
    c.live = p.get_strings("live_topics");
    c.stall_after_s = p.get_double("stall_after_s");
    auto d = std::make_shared<Detector>(c);
    std::vector<std::string> topics = c.chain;
    for (const auto& t : c.live)
      if (std::find(topics.begin(), topics.end(), t) == topics.end()) topics.push_back(t);
    for (const auto& t : c.entry)
      if (std::find(c.chain.begin(), c.chain.end(), t) == c.chain.end())
        throw rt::ConfigError("parameter 'entry_topics': '" + t + "' is not in 'chain'");
    for (const auto& t : c.terminal)
      if (std::find(c.chain.begin(), c.chain.end(), t) == c.chain.end())
        throw rt::ConfigError("parameter 'terminal_topics': '" + t + "' is not in 'chain'");
    // The rules read the entry, terminal and live topics only; the stages between serve the report
    // (where the stuck frames got to). Read while frames get through, they were a third of the
    // detector's samples for nothing; read from half of stall_after_s on, they name the same stage:
    // the frames stuck then keep entering and reach it.
    auto in = [](const std::vector<std::string>& list, const std::string& t) {
      return std::find(list.begin(), list.end(), t) != list.end();
    };
    const bool always = p.get_bool("watch_stages_always");
    for (const auto& topic : topics) {
      const Watch watch = watcher_for(topic);
      if (!always && in(c.chain, topic) && !in(c.entry, topic) && !in(c.terminal, topic) && !in(c.live, topic))
        d->between.push_back(topic);
      else
        watch(node, topic, d);
    }
    const double pairing_hold_s = p.get_double("pairing_hold_s");
    const double watch_between_after_s = c.stall_after_s / 2;
    node.every(std::chrono::milliseconds(200), [d, &node, pairing_hold_s, watch_between_after_s] {
      if (d->stalled) return;
      const auto behind_s = d->progress.behind_for_s(d->now_s());
      if (!d->between.empty() && d->between_subscriptions.empty() && behind_s && *behind_s >= watch_between_after_s) {
        node.log().info("frames have not got through for ", *behind_s, " s: watching the stages between too");
        for (const auto& topic : d->between) d->between_subscriptions.push_back(watcher_for(topic)(node, topic, d));
      } else if (!d->between_subscriptions.empty() && (!behind_s || *behind_s < watch_between_after_s / 2)) {
        // Through again (a held stall healed): back to the rules' topics alone.
        for (auto& s : d->between_subscriptions) node.unsubscribe(s);
        d->between_subscriptions.clear();
      }
      const auto stall = d->progress.check(d->now_s());
      if (!stall) {
        d->holding_since_s.reset();
        return;
      }
      // Frames stopped at a pair that Fast DDS left unpaired: the pairing watch is healing it
      // (pairing_watch.hpp), which takes longer than stall_after_s; the verdict waits for it.
      if (const auto unpaired = node.unpaired_pair();
          unpaired && (!d->holding_since_s || d->now_s() - *d->holding_since_s < pairing_hold_s)) {
        if (!d->holding_since_s) {
          d->holding_since_s = d->now_s();
          node.log().warn(*stall, "; held while ", *unpaired, " (the pairing watch restarts one side; at most ",
                          pairing_hold_s, " s more)");
        }
        return;
      }
      d->stalled = true;
      node.log().error(*stall);
      node.set_status(rt::Health::Error, "stalled");
      node.shutdown(1);
    });
    if (const double period = p.get_double("report_period_s"); period > 0)
      node.every(std::chrono::nanoseconds(static_cast<int64_t>(period * 1e9)),
                 [d, &node] { node.log().info(d->progress.progress_line()); });
    node.on_stop([d, &node] { node.log().info(d->progress.progress_line()); });
    node.set_status(rt::Health::Ok, "watching");
  }, stall_detector_options());
}
