#include "conbe/cognition/normalisation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace conbe::cognition {

namespace {
void require_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw std::invalid_argument(what + " is " + (std::isnan(x) ? "NaN" : "infinite"));
}
}  // namespace

void Range::validate(const std::string& what) const {
  if (!std::isfinite(min) || !std::isfinite(max) || !(min < max)) {
    std::ostringstream out;
    out << what << ": range [" << min << ", " << max << "] needs finite ends with min < max";
    throw std::invalid_argument(out.str());
  }
}

double min_max(double x, const Range& raw, const Range& target, const std::string& what) {
  require_finite(x, what);
  return (x - raw.min) / (raw.max - raw.min) * (target.max - target.min) + target.min;  // eq. 4-25
}

double min_max_unit(double x, const Range& raw, const std::string& what) {
  require_finite(x, what);
  const double unit = (x - raw.min) / (raw.max - raw.min);  // eq. 4-26
  return std::clamp(unit, 0.0, 1.0);
}

}  // namespace conbe::cognition
