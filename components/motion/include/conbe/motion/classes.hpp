#pragma once
// The behaviors and emotions of Table 4.2, in the index order of the Behavior and Emotion topics,
// and the colour class each behavior is about. (Motion's own copy until a shared header exists.)

#include <cstddef>
#include <cstdint>
#include <optional>

namespace conbe::motion {

enum class Behavior : uint8_t {
  LookAroundGreen = 0,
  InterestGreen = 1,
  ApproachGreen = 2,
  CatchGreen = 3,
  InterestFlesh = 4,
  LookAroundBlue = 5,
  AlertBlue = 6,
  AvoidBlue = 7,
  AlertFlesh = 8,
};
inline constexpr std::size_t kBehaviorCount = 9;

enum class Emotion : uint8_t { Neutral = 0, Hope = 1, Happiness = 2, Sadness = 3, Fear = 4, Disgust = 5 };
inline constexpr std::size_t kEmotionCount = 6;

/// The colour classes of features/{head,hand} (Table 4.1).
enum class ColorClass : uint8_t { Red = 0, Flesh = 1, Green = 2, Blue = 3 };
inline constexpr std::size_t kColorClassCount = 4;

/// The motion primitive a behavior runs.
enum class Primitive : uint8_t { LookAround, Interest, Approach, Catch, Alert, Avoid };

[[nodiscard]] std::optional<Behavior> behavior_from_index(unsigned index);
[[nodiscard]] std::optional<Emotion> emotion_from_index(unsigned index);
[[nodiscard]] const char* to_string(Behavior behavior);
[[nodiscard]] const char* to_string(Emotion emotion);
[[nodiscard]] const char* to_string(Primitive primitive);
/// The object a behavior is about (Table 4.2): green, blue or flesh colour (a person).
[[nodiscard]] ColorClass target_class(Behavior behavior);
[[nodiscard]] Primitive primitive_of(Behavior behavior);

}  // namespace conbe::motion
