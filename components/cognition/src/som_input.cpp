#include "conbe/cognition/som_input.hpp"

#include "conbe/cognition/classes.hpp"

#include <cmath>

namespace conbe::cognition {

void InputRanges::validate() const {
  motivation_abs.validate("motivation range");
  slope_abs_per_s.validate("motivation slope range");
  green_ratio.validate("green ratio range");
  blue_ratio.validate("blue ratio range");
  flesh_ratio.validate("flesh ratio range");
}

Eigen::VectorXd som_input(const RawInput& raw, const InputRanges& ranges) {
  Eigen::VectorXd x(static_cast<Eigen::Index>(kFeatureCount));
  // Table 4.3
  x[index(Feature::MotiFlag)] = raw.motivation_positive ? 1.0 : 0.0;
  x[index(Feature::MotiValue)] = min_max_unit(std::fabs(raw.motivation), ranges.motivation_abs, "motivation");
  x[index(Feature::MotiSlopeFlag)] = raw.slope_positive ? 1.0 : 0.0;
  x[index(Feature::MotiSlopeValue)] =
      min_max_unit(std::fabs(raw.motivation_slope_per_s), ranges.slope_abs_per_s, "motivation slope");
  x[index(Feature::Green)] = min_max_unit(raw.green_ratio, ranges.green_ratio, "green pixel ratio");
  x[index(Feature::Blue)] = min_max_unit(raw.blue_ratio, ranges.blue_ratio, "blue pixel ratio");
  x[index(Feature::Flesh)] = min_max_unit(raw.flesh_ratio, ranges.flesh_ratio, "flesh pixel ratio");
  return x;
}

}  // namespace conbe::cognition
