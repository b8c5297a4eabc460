// conbe-behavior: the behavior selection (§4.3.2) as a process.
//   in:  emotion (read with Qos::Pipeline: every sample, see docs/expression.md), factors (Qos::Pipeline),
//        joined exactly on the frame sequence number
//   out: behavior (Qos::State)            Behavior_{k+1}, the selected behavior, the expressed emotion
//        behavior/matrix (Qos::State)     the C used for that step (4-33, 4-34), column-major
// Before the first pair, behavior/matrix holds q' (the initial C) and nothing is on behavior.
#include "conbe/behavior/behavior_config.hpp"
#include "conbe/behavior/behavior_model.hpp"
#include "conbe/frame_join/frame_join.hpp"
#include "conbe/markov/transition_matrix_msg.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/vocabulary/som_feature.hpp"

#include <memory>
#include <string>

namespace {

using conbe_msgs::msg::BehaviorState;
using conbe_msgs::msg::EmotionState;
using conbe_msgs::msg::Factors;
using conbe_msgs::msg::FrameRef;
using conbe_msgs::msg::TransitionMatrix;
namespace beh = conbe::behavior;
using conbe::markov::to_message;

/// Everything the callbacks share (they run one at a time on the spin thread).
struct BehaviorProcess {
  beh::BehaviorModel model;
  conbe::FrameJoin<EmotionState, Factors> join;
  conbe::rt::Publisher<BehaviorState> behavior_pub;
  conbe::rt::Publisher<TransitionMatrix> matrix_pub;

  void on_pair(const EmotionState& emotion, const Factors& factors, conbe::rt::Node& node) {
    beh::EmotionVector p{}, e{};
    beh::BehaviorVector b{};
    for (std::size_t i = 0; i < conbe::kEmotionCount; ++i) {
      p[i] = emotion.probabilities()[i];
      e[i] = factors.affective()[i];
    }
    for (std::size_t i = 0; i < conbe::kBehaviorCount; ++i) b[i] = factors.behavioral()[i];
    // Green, Blue, Flesh of Table 4.3: the colour's pixel ratio is above zero.
    const auto& input = factors.som_input();
    const beh::ObjectsInView in_view{input[conbe::index(conbe::Feature::Green)] > 0.0,
                                     input[conbe::index(conbe::Feature::Blue)] > 0.0,
                                     input[conbe::index(conbe::Feature::Flesh)] > 0.0};
    const beh::BehaviorStep step = model.step(p, b, e, in_view);
    BehaviorState out;
    out.frame(factors.frame());
    for (std::size_t i = 0; i < conbe::kBehaviorCount; ++i) out.probabilities()[i] = step.probabilities[i];
    out.selected(static_cast<uint8_t>(step.selected));
    out.emotion(emotion.expressed());
    out.step(step.step);
    // The state first: it is the next stage's input; the matrix only watchers read (the frame's
    // path to the bus was 0.3 ms longer behind it, issue 18).
    behavior_pub.publish(out);
    matrix_pub.publish(to_message(model.transition(), factors.frame()));
    node.set_value("step", static_cast<double>(step.step));
    node.set_value("selected", std::string(conbe::name(step.selected)));
    node.set_value("join_dropped", static_cast<double>(join.dropped()));
  }
};

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::publishes<BehaviorState>("behavior", Qos::State, "the selected behavior, eqs. 4-32..4-34"),
          conbe::rt::publishes<TransitionMatrix>("behavior/matrix", Qos::State, "the transition matrix in use"),
          conbe::rt::subscribes<EmotionState>("emotion", Qos::Pipeline, "the emotional state"),
          conbe::rt::subscribes<Factors>("factors", Qos::Pipeline, "the behavioral factors")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  beh::declare_behavior_parameters(params);
  return conbe::rt::run_component("behavior", params, argc, argv, [](conbe::rt::Node& node) {
    const beh::BehaviorModelConfig config = beh::behavior_model_config(node.params());
    auto process = std::make_shared<BehaviorProcess>(BehaviorProcess{
        beh::BehaviorModel(config),
        conbe::FrameJoin<EmotionState, Factors>(static_cast<std::size_t>(node.params().get_int("join_capacity"))),
        node.publisher<BehaviorState>("behavior", conbe::rt::Qos::State),
        node.publisher<TransitionMatrix>("behavior/matrix", conbe::rt::Qos::State)});
    process->matrix_pub.publish(to_message(process->model.transition(), FrameRef{}));

    node.subscribe<EmotionState>("emotion", conbe::rt::Qos::Pipeline, [process, &node](const EmotionState& m) {
      if (auto pair = process->join.push_left(m.frame().seq(), m)) process->on_pair(pair->first, pair->second, node);
    });
    node.subscribe<Factors>("factors", conbe::rt::Qos::Pipeline, [process, &node](const Factors& m) {
      if (auto pair = process->join.push_right(m.frame().seq(), m)) process->on_pair(pair->first, pair->second, node);
    });
    node.set_status(conbe::rt::Health::Ok, std::string("running (") + std::string(conbe::markov::name(config.mode)) + ", " +
                                               std::string(conbe::markov::name(config.selection)) + ")");
  }, conbe::rt::with_interface(conbe::rt::NodeOptions::described(
         "The behavior selection of thesis 4.3.2: emotion and factors -> behavior"),
     declared_topics()));
}
