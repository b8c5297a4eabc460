#pragma once
// The robot's emotions and behaviors (thesis Table 4.2), in the index order of every topic that
// carries them (factors, emotion, behavior; see idl/conbe_msgs/msg/{Emotion,Behavior}.idl).
// Header-only (target conbe_classes), so expression and motion need not link the SOM.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace conbe::cognition {

enum class Emotion : uint8_t { Neutral = 0, Hope, Happiness, Sadness, Fear, Disgust };
inline constexpr std::size_t kEmotionCount = 6;

enum class Behavior : uint8_t {
  LookAroundGreen = 0,  // Look around (green object)   liking
  InterestGreen,        // Interest (green object)      liking
  ApproachGreen,        // Approach (green object)      liking
  CatchGreen,           // Catch (green object)         liking
  InterestFlesh,        // Interest (flesh-color)       liking
  LookAroundBlue,       // Look around (blue object)    disliking
  AlertBlue,            // Be alert (blue object)       disliking
  AvoidBlue,            // Avoid (blue object)          disliking
  AlertFlesh,           // Be alert (flesh-color)       disliking
};
inline constexpr std::size_t kBehaviorCount = 9;

inline constexpr std::array<std::string_view, kEmotionCount> kEmotionNames{
    "Neutral", "Hope", "Happiness", "Sadness", "Fear", "Disgust"};
inline constexpr std::array<std::string_view, kBehaviorCount> kBehaviorNames{
    "LookAroundGreen", "InterestGreen", "ApproachGreen", "CatchGreen", "InterestFlesh",
    "LookAroundBlue",  "AlertBlue",     "AvoidBlue",     "AlertFlesh"};

[[nodiscard]] constexpr std::size_t index(Emotion e) { return static_cast<std::size_t>(e); }
[[nodiscard]] constexpr std::size_t index(Behavior b) { return static_cast<std::size_t>(b); }
[[nodiscard]] constexpr std::string_view name(Emotion e) { return kEmotionNames[index(e)]; }
[[nodiscard]] constexpr std::string_view name(Behavior b) { return kBehaviorNames[index(b)]; }

/// Positive emotions of Table 4.2 (Neutral, Hope, Happiness); the others are negative.
[[nodiscard]] constexpr bool is_positive(Emotion e) { return index(e) <= index(Emotion::Happiness); }
/// Liking behaviors of Table 4.2 (the first five); the others are disliking.
[[nodiscard]] constexpr bool is_liking(Behavior b) { return index(b) <= index(Behavior::InterestFlesh); }

[[nodiscard]] constexpr std::optional<Emotion> emotion_from_name(std::string_view text) {
  for (std::size_t i = 0; i < kEmotionCount; ++i)
    if (kEmotionNames[i] == text) return static_cast<Emotion>(i);
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<Behavior> behavior_from_name(std::string_view text) {
  for (std::size_t i = 0; i < kBehaviorCount; ++i)
    if (kBehaviorNames[i] == text) return static_cast<Behavior>(i);
  return std::nullopt;
}

/// The seven SOM inputs of Table 4.3, in this order in every input vector and pattern file.
enum class Feature : uint8_t { MotiFlag = 0, MotiValue, MotiSlopeFlag, MotiSlopeValue, Green, Blue, Flesh };
inline constexpr std::size_t kFeatureCount = 7;
inline constexpr std::array<std::string_view, kFeatureCount> kFeatureNames{
    "Moti_flag", "Moti_value", "Moti_slope_flag", "Moti_slope_value", "Green", "Blue", "Flesh"};
[[nodiscard]] constexpr std::size_t index(Feature f) { return static_cast<std::size_t>(f); }

}  // namespace conbe::cognition
