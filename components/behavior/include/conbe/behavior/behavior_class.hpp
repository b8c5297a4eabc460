#pragma once
// The nine behaviors of Conbe-I (Table 4.2), in the index order of the `behavior` topic
// (idl/conbe_msgs/msg/Behavior.idl) and of the behavioral factors b[9] (4-27).
//
// Note: the rows of C in (4-33) list them in another order (In(F) after Avo(B)); C's rows here
// follow this enum, and the YAML names every entry, so q'1..q'54 need no positional numbering.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace conbe::behavior {

enum class BehaviorClass : uint8_t {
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

inline constexpr std::array<std::string_view, kBehaviorCount> kBehaviorNames = {
    "look_around_green", "interest_green", "approach_green", "catch_green", "interest_flesh",
    "look_around_blue",  "alert_blue",     "avoid_blue",     "alert_flesh"};

[[nodiscard]] constexpr std::size_t index(BehaviorClass b) { return static_cast<std::size_t>(b); }
[[nodiscard]] constexpr std::string_view name(BehaviorClass b) { return kBehaviorNames[index(b)]; }

[[nodiscard]] constexpr std::optional<BehaviorClass> behavior_from_name(std::string_view text) {
  for (std::size_t i = 0; i < kBehaviorCount; ++i) {
    if (kBehaviorNames[i] == text) return static_cast<BehaviorClass>(i);
  }
  return std::nullopt;
}

}  // namespace conbe::behavior
