#include "conbe/motion/classes.hpp"

namespace conbe::motion {

std::optional<Behavior> behavior_from_index(unsigned index) {
  if (index >= kBehaviorCount) return std::nullopt;
  return static_cast<Behavior>(index);
}

std::optional<Emotion> emotion_from_index(unsigned index) {
  if (index >= kEmotionCount) return std::nullopt;
  return static_cast<Emotion>(index);
}

const char* to_string(Primitive primitive) {
  switch (primitive) {
    case Primitive::LookAround: return "look_around";
    case Primitive::Interest: return "interest";
    case Primitive::Approach: return "approach";
    case Primitive::Catch: return "catch";
    case Primitive::Alert: return "alert";
    case Primitive::Avoid: return "avoid";
  }
  return "?";
}

ColorClass target_class(Behavior behavior) {
  switch (behavior) {
    case Behavior::LookAroundGreen:
    case Behavior::InterestGreen:
    case Behavior::ApproachGreen:
    case Behavior::CatchGreen: return ColorClass::Green;
    case Behavior::InterestFlesh:
    case Behavior::AlertFlesh: return ColorClass::Flesh;
    case Behavior::LookAroundBlue:
    case Behavior::AlertBlue:
    case Behavior::AvoidBlue: return ColorClass::Blue;
  }
  return ColorClass::Green;
}

Primitive primitive_of(Behavior behavior) {
  switch (behavior) {
    case Behavior::LookAroundGreen:
    case Behavior::LookAroundBlue: return Primitive::LookAround;
    case Behavior::InterestGreen:
    case Behavior::InterestFlesh: return Primitive::Interest;
    case Behavior::ApproachGreen: return Primitive::Approach;
    case Behavior::CatchGreen: return Primitive::Catch;
    case Behavior::AlertBlue:
    case Behavior::AlertFlesh: return Primitive::Alert;
    case Behavior::AvoidBlue: return Primitive::Avoid;
  }
  return Primitive::Alert;
}

}  // namespace conbe::motion
