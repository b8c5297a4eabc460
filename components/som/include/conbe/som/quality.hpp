#pragma once
// Measures of a trained map (§2.1.4) and the pictures' raw data.

#include "conbe/som/som.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace conbe::som {

/// E_qe of (2-20): mean Euclidean distance of each row of `data` to its BMU's weights.
[[nodiscard]] double quantization_error(const Som& som, const Eigen::MatrixXd& data);

/// E_te of (2-21): the fraction of rows of `data` whose first and second BMUs are not adjacent.
/// Adjacency::Lattice (the default) counts the 4 lattice neighbours on a rectangular map and the 6
/// on a hexagonal one; Adjacency::Moore counts the 8 of a rectangular map.
[[nodiscard]] double topographic_error(const Som& som, const Eigen::MatrixXd& data,
                                       Adjacency adjacency = Adjacency::Lattice);

/// U-matrix: for every node, the mean weight-space distance to its adjacent nodes.
[[nodiscard]] Eigen::VectorXd u_matrix(const Som& som, Adjacency adjacency = Adjacency::Lattice);

/// For every node, how many rows of `data` have it as BMU.
[[nodiscard]] std::vector<std::size_t> hit_counts(const Som& som, const Eigen::MatrixXd& data);

}  // namespace conbe::som
