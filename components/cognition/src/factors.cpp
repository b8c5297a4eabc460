#include "conbe/cognition/factors.hpp"

#include <cmath>
#include <stdexcept>

namespace conbe::cognition {

Eigen::VectorXd node_similarities(const som::Som& som, const Eigen::VectorXd& x, double width) {
  if (!(width > 0.0) || !std::isfinite(width)) throw std::invalid_argument("factor similarity width must be > 0");
  const Eigen::VectorXd d = som.distances(x);  // eq. 4-20; checks x
  return (-d.array().square() / (2.0 * width * width)).exp().matrix();
}

Eigen::VectorXd class_factors(const som::Som& som, const std::vector<int>& labels, std::size_t classes,
                              const Eigen::VectorXd& x, double width) {
  if (labels.size() != som.size()) throw std::invalid_argument("factor labels do not match the map size");
  const Eigen::VectorXd w = node_similarities(som, x, width);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(classes));
  Eigen::VectorXd count = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(classes));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const int k = labels[i];
    if (k < 0 || static_cast<std::size_t>(k) >= classes) throw std::invalid_argument("factor label out of range");
    sum[k] += w[static_cast<Eigen::Index>(i)];
    count[k] += 1.0;
  }
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(classes));
  for (Eigen::Index k = 0; k < out.size(); ++k) {
    if (count[k] > 0.0) out[k] = sum[k] / count[k];  // eqs. 4-27, 4-28
  }
  return out;
}

}  // namespace conbe::cognition
