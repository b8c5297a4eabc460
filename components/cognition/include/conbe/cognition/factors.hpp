#pragma once
// The behavioral and affective factors (4-27, 4-28), read so that they depend on the current input.
//
// (4-27) b_k = (1/m) sum_i w_i^k and (4-28) e_j = (1/n) sum_i w_i^j average "the weights of each
// group". We read a group as the nodes labelled with that class (labels.hpp: the class of the
// pattern nearest to the node's weights after training), and the weight w_i of node i for the
// current input x as its similarity to x:
//     w_i(x) = exp(-||x - w_i||^2 / (2 rho^2))   in (0, 1], rho = similarity width
// So a class's factor is the mean similarity of its nodes to the current input: in [0, 1], largest
// for the class whose region of the map x falls in (Figs. 4-27, 4-28 draw exactly these weights).
// A class without nodes has factor 0.

#include "conbe/som/som.hpp"

#include <Eigen/Core>

#include <vector>

namespace conbe::cognition {

/// w_i(x) for every node i (the picture of Figs. 4-27/4-28). Throws std::invalid_argument on NaN input.
[[nodiscard]] Eigen::VectorXd node_similarities(const som::Som& som, const Eigen::VectorXd& x, double width);

/// (4-27)/(4-28): one factor per class, each in [0, 1]. labels[i] in [0, classes).
[[nodiscard]] Eigen::VectorXd class_factors(const som::Som& som, const std::vector<int>& labels, std::size_t classes,
                                            const Eigen::VectorXd& x, double width);

}  // namespace conbe::cognition
