#pragma once
// The six emotional expressions of Conbe-I (Table 4.2), in the index order of the `emotion` topic
// (idl/conbe_msgs/msg/Emotion.idl) and of the affective factors e[6] (4-28).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace conbe::emotion {

enum class EmotionClass : uint8_t { Neutral = 0, Hope = 1, Happiness = 2, Sadness = 3, Fear = 4, Disgust = 5 };

inline constexpr std::size_t kEmotionCount = 6;

/// snake_case names, as used in the YAML configuration and the timeline CSV.
inline constexpr std::array<std::string_view, kEmotionCount> kEmotionNames = {
    "neutral", "hope", "happiness", "sadness", "fear", "disgust"};

[[nodiscard]] constexpr std::size_t index(EmotionClass e) { return static_cast<std::size_t>(e); }
[[nodiscard]] constexpr std::string_view name(EmotionClass e) { return kEmotionNames[index(e)]; }

/// The class named `text` (snake_case), or nullopt.
[[nodiscard]] constexpr std::optional<EmotionClass> emotion_from_name(std::string_view text) {
  for (std::size_t i = 0; i < kEmotionCount; ++i) {
    if (kEmotionNames[i] == text) return static_cast<EmotionClass>(i);
  }
  return std::nullopt;
}

}  // namespace conbe::emotion
