#pragma once
// A self-organizing map: a lattice (grid.hpp) whose every node j carries a weight vector w_j (2-10).
//
// Weights are stored as one Eigen matrix of nodes x dim, column-major: each input dimension is a
// contiguous array over the nodes, so the distance (4-20) and the update (2-18) vectorise across
// nodes. Ties in the BMU search go to the lowest node index.

#include "conbe/som/grid.hpp"
#include "conbe/som/random.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace conbe::som {

struct BestTwo {
  std::size_t first = 0;        // the BMU c (4-21)
  std::size_t second = 0;       // the second-best matching unit (for 2-21)
  double first_distance = 0.0;  // ||x - w_c||
};

class Som {
 public:
  /// All weights zero until randomize() or set_weights(). dim >= 1.
  Som(Grid grid, std::size_t dim);

  [[nodiscard]] const Grid& grid() const { return grid_; }
  [[nodiscard]] std::size_t dim() const { return static_cast<std::size_t>(weights_.cols()); }
  [[nodiscard]] std::size_t size() const { return grid_.size(); }

  /// nodes x dim; row j is w_j (2-10).
  [[nodiscard]] const Eigen::MatrixXd& weights() const { return weights_; }
  [[nodiscard]] Eigen::VectorXd weight(std::size_t node) const { return weights_.row(static_cast<Eigen::Index>(node)).transpose(); }
  /// Throws std::invalid_argument on a wrong shape or a non-finite value.
  void set_weights(const Eigen::MatrixXd& weights);

  /// Step 1 of §4.2.1: w_j(0) uniform in [0, 1), drawn node by node, dimension by dimension.
  void randomize(Random& random);

  /// d_j of (4-20) for every node. Throws std::invalid_argument on a wrong size or non-finite input.
  [[nodiscard]] Eigen::VectorXd distances(const Eigen::VectorXd& x) const;
  /// c of (4-21) = (2-11).
  [[nodiscard]] std::size_t bmu(const Eigen::VectorXd& x) const;
  /// The two best matching units (2-21); with a single node, second == first.
  [[nodiscard]] BestTwo best_two(const Eigen::VectorXd& x) const;

  /// One step of (2-18): w_j += eta * h_jc * (x - w_j) for every node j, h_jc the gaussian of
  /// (2-12) around c with radius sigma. Rows of the lattice whose largest factor eta * h is below
  /// `floor` are skipped (floor = 0: every node is updated, exactly as (2-18)).
  void update(const Eigen::VectorXd& x, std::size_t c, double eta, double sigma, double floor = 0.0);

  /// Throws std::invalid_argument unless x has dim() finite entries ("input[3] is NaN").
  void check_input(const Eigen::VectorXd& x) const;

 private:
  /// Squared distances into `out` (size nodes).
  void distances_sq(const Eigen::VectorXd& x, Eigen::ArrayXd& out) const;

  Grid grid_;
  Eigen::MatrixXd weights_;
};

}  // namespace conbe::som
