// conbe-emotion: the emotional state transition (§4.3.1) as a process.
//   in:  factors (Qos::Pipeline)          affective factors e[6] of one frame
//   out: emotion (Qos::State)             Emotion_{k+1}, the expressed emotion, k+1
//        emotion/matrix (Qos::State)      the A used for that step (4-30, 4-31), column-major
// Before the first factors arrive, emotion/matrix holds q (the initial A) and nothing is on emotion.
#include "conbe/emotion/emotion_config.hpp"
#include "conbe/emotion/emotion_model.hpp"
#include "conbe/markov/transition_matrix_msg.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/vocabulary/som_feature.hpp"

#include <memory>
#include <string>

namespace {

using conbe_msgs::msg::EmotionState;
using conbe_msgs::msg::Factors;
using conbe_msgs::msg::FrameRef;
using conbe_msgs::msg::TransitionMatrix;
namespace emo = conbe::emotion;
using conbe::markov::to_message;

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::publishes<EmotionState>("emotion", Qos::State, "the emotional state, eqs. 4-29..4-31"),
          conbe::rt::publishes<TransitionMatrix>("emotion/matrix", Qos::State, "the transition matrix in use"),
          conbe::rt::subscribes<Factors>("factors", Qos::Pipeline, "the affective factors")};
}

}  // namespace

int main(int argc, char** argv) {
  conbe::rt::Parameters params;
  emo::declare_emotion_parameters(params);
  return conbe::rt::run_component("emotion", params, argc, argv, [](conbe::rt::Node& node) {
    const emo::EmotionModelConfig config = emo::emotion_model_config(node.params());
    auto model = std::make_shared<emo::EmotionModel>(config);
    auto emotion_pub = node.publisher<EmotionState>("emotion", conbe::rt::Qos::State);
    auto matrix_pub = node.publisher<TransitionMatrix>("emotion/matrix", conbe::rt::Qos::State);
    matrix_pub.publish(to_message(model->transition(), FrameRef{}));

    node.subscribe<Factors>("factors", conbe::rt::Qos::Pipeline,
                            [model, emotion_pub, matrix_pub, &node](const Factors& factors) {
                              emo::EmotionVector e{};
                              for (std::size_t i = 0; i < conbe::kEmotionCount; ++i) e[i] = factors.affective()[i];
                              // Green, Blue, Flesh of Table 4.3: a colour's pixel ratio above zero.
                              const auto& input = factors.som_input();
                              const bool object_in_view = input[conbe::index(conbe::Feature::Green)] > 0.0 ||
                                                          input[conbe::index(conbe::Feature::Blue)] > 0.0 ||
                                                          input[conbe::index(conbe::Feature::Flesh)] > 0.0;
                              const emo::EmotionStep step = model->step(e, object_in_view);
                              EmotionState out;
                              out.frame(factors.frame());
                              for (std::size_t i = 0; i < conbe::kEmotionCount; ++i) out.probabilities()[i] = step.probabilities[i];
                              out.expressed(static_cast<uint8_t>(step.expressed));
                              out.step(step.step);
                              // The state first: it is the next stage's input; the matrix only watchers read (the frame's
                              // path to the bus was 0.3 ms longer behind it, issue 18).
                              emotion_pub.publish(out);
                              matrix_pub.publish(to_message(model->transition(), factors.frame()));
                              node.set_value("step", static_cast<double>(step.step));
                              node.set_value("expressed", std::string(conbe::name(step.expressed)));
                            });
    node.set_status(conbe::rt::Health::Ok, std::string("running (") + std::string(conbe::markov::name(config.mode)) + ", " +
                                               std::string(conbe::markov::name(config.selection)) + ")");
  }, conbe::rt::with_interface(conbe::rt::NodeOptions::described(
         "The emotional state transition of thesis 4.3.1 (Markov model): factors -> emotion"),
     declared_topics()));
}
