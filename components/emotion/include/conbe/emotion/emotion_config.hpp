#pragma once
// The parameters of conbe-emotion (bringup/config/emotion.yaml) and their reading into an
// EmotionModelConfig. Part of the library conbe_emotion_config (links the runtime's config reader),
// so the process and the tests read the same file the same way.

#include "conbe/emotion/emotion_model.hpp"
#include "conbe/runtime/parameters.hpp"

namespace conbe::emotion {

/// Declares mode, selection, seed, factor_gain, factor_scaling, initial_emotion and the section q.
void declare_emotion_parameters(rt::Parameters& params);

/// Reads loaded parameters; throws rt::ConfigError naming file, line and key.
[[nodiscard]] EmotionModelConfig emotion_model_config(const rt::Parameters& params);

}  // namespace conbe::emotion
