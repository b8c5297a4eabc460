#include "conbe/motion/arm_geometry.hpp"

#include <cassert>
#include <cmath>

namespace conbe::motion {

double ArmGeometry::link_m(int joint) const {
  switch (joint) {
    case 1: return 0.0;
    case 2: return l2_m;
    case 3: return l3_m;
    case 4: return l4_m;
    case 5: return l5_m;
    case 6: return l6_m;
    default: assert(false && "joint index out of 1..6"); return 0.0;
  }
}

bool ArmGeometry::valid() const {
  for (double l : {l2_m, l3_m, l4_m, l5_m, l6_m}) {
    if (!std::isfinite(l) || l <= 0.0) return false;
  }
  return true;
}

}  // namespace conbe::motion
