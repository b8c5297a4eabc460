#pragma once
// Node labels: after training, each node takes the class of the training pattern nearest to its
// weight vector (ties: the lower class index). A map then classifies an input by its BMU's label.

#include "conbe/som/som.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace conbe::som {

/// `patterns` is P x dim; row p is the pattern of class p. Returns one class index per node.
[[nodiscard]] std::vector<int> label_nodes(const Som& som, const Eigen::MatrixXd& patterns);

/// The label of x's BMU.
[[nodiscard]] int classify(const Som& som, const std::vector<int>& labels, const Eigen::VectorXd& x);

}  // namespace conbe::som
