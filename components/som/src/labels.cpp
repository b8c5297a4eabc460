#include "conbe/som/labels.hpp"

#include <stdexcept>
#include <string>

namespace conbe::som {

std::vector<int> label_nodes(const Som& som, const Eigen::MatrixXd& patterns) {
  if (patterns.rows() == 0) throw std::invalid_argument("labelling a SOM needs at least one pattern");
  if (static_cast<std::size_t>(patterns.cols()) != som.dim()) {
    throw std::invalid_argument("label patterns have " + std::to_string(patterns.cols()) + " columns, the map expects " +
                                std::to_string(som.dim()));
  }
  std::vector<int> labels(som.size(), 0);
  const Eigen::MatrixXd& w = som.weights();
  for (Eigen::Index j = 0; j < w.rows(); ++j) {
    Eigen::Index best = 0;
    (patterns.rowwise() - w.row(j)).rowwise().squaredNorm().minCoeff(&best);
    labels[static_cast<std::size_t>(j)] = static_cast<int>(best);
  }
  return labels;
}

int classify(const Som& som, const std::vector<int>& labels, const Eigen::VectorXd& x) {
  if (labels.size() != som.size()) throw std::invalid_argument("SOM labels do not match the map size");
  return labels[som.bmu(x)];
}

}  // namespace conbe::som
