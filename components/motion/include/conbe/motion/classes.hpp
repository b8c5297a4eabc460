#pragma once
// The behaviors and emotions of Table 4.2 (shared with cognition, conbe/cognition/classes.hpp), the
// colour class each behavior is about, and the motion primitive it runs.

#include "conbe/cognition/classes.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>

namespace conbe::motion {

using Behavior = conbe::cognition::Behavior;  // Table 4.2, the shared order of the topics
using Emotion = conbe::cognition::Emotion;
using conbe::cognition::kBehaviorCount;
using conbe::cognition::kEmotionCount;

/// The colour classes of features/{head,hand} (Table 4.1).
enum class ColorClass : uint8_t { Red = 0, Flesh = 1, Green = 2, Blue = 3 };
inline constexpr std::size_t kColorClassCount = 4;

/// The motion primitive a behavior runs.
enum class Primitive : uint8_t { LookAround, Interest, Approach, Catch, Alert, Avoid };

[[nodiscard]] std::optional<Behavior> behavior_from_index(unsigned index);
[[nodiscard]] std::optional<Emotion> emotion_from_index(unsigned index);
// Names: conbe::cognition::name(Behavior), name(Emotion).
[[nodiscard]] const char* to_string(Primitive primitive);
/// The object a behavior is about (Table 4.2): green, blue or flesh colour (a person).
[[nodiscard]] ColorClass target_class(Behavior behavior);
[[nodiscard]] Primitive primitive_of(Behavior behavior);

}  // namespace conbe::motion
