#pragma once
// Min-max normalisation of the raw SOM inputs (4-25, 4-26), with configured ranges.

#include <string>

namespace conbe::cognition {

/// A closed range [min, max] of a raw feature, in that feature's unit.
struct Range {
  double min = 0.0;
  double max = 1.0;
  /// Throws std::invalid_argument ("<what>: ...") unless both ends are finite and min < max.
  void validate(const std::string& what) const;
};

/// (4-25): x scaled from `raw` to `target`. Not clamped. Throws std::invalid_argument on NaN/inf.
[[nodiscard]] double min_max(double x, const Range& raw, const Range& target, const std::string& what);

/// (4-26): x scaled from `raw` to [0, 1], then clamped to [0, 1] so a raw value outside its
/// configured range saturates (the SOM's inputs stay in the unit cube of Table 4.3).
/// Throws std::invalid_argument naming `what` on a NaN or infinite x.
[[nodiscard]] double min_max_unit(double x, const Range& raw, const std::string& what);

}  // namespace conbe::cognition
