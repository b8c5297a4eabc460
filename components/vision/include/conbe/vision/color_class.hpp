#pragma once
// The four colour classes of thesis §4.1.1.1 (Table 4.1): red, flesh, green, blue. Every other
// colour is "other" and is not reported.

#include <array>
#include <cstddef>
#include <string_view>

namespace conbe::vision {

enum class ColorClass : int { Red = 0, Flesh = 1, Green = 2, Blue = 3 };

inline constexpr std::size_t kColorClassCount = 4;
inline constexpr std::array<ColorClass, kColorClassCount> kAllColorClasses{
    ColorClass::Red, ColorClass::Flesh, ColorClass::Green, ColorClass::Blue};

/// "red", "flesh", "green", "blue": the names used in YAML, JSON and the Features message.
[[nodiscard]] constexpr std::string_view name(ColorClass c) {
  constexpr std::array<std::string_view, kColorClassCount> names{"red", "flesh", "green", "blue"};
  return names[static_cast<std::size_t>(c)];
}

[[nodiscard]] constexpr std::size_t index(ColorClass c) { return static_cast<std::size_t>(c); }

}  // namespace conbe::vision
