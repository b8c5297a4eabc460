#include "conbe/som/som.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::som {


Som::Som(Grid grid, std::size_t dim) : grid_(grid) {
  if (dim == 0) throw std::invalid_argument("SOM input dimension must be >= 1");
  weights_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(grid_.size()), static_cast<Eigen::Index>(dim));
}

void Som::set_weights(const Eigen::MatrixXd& weights) {
  if (weights.rows() != weights_.rows() || weights.cols() != weights_.cols()) {
    throw std::invalid_argument("SOM weights must be " + std::to_string(weights_.rows()) + " x " +
                                std::to_string(weights_.cols()) + ", got " + std::to_string(weights.rows()) +
                                " x " + std::to_string(weights.cols()));
  }
  if (!weights.allFinite()) throw std::invalid_argument("SOM weights contain a non-finite value");
  weights_ = weights;
}

void Som::randomize(Random& random) {
  for (Eigen::Index j = 0; j < weights_.rows(); ++j) {
    for (Eigen::Index k = 0; k < weights_.cols(); ++k) weights_(j, k) = random.uniform01();
  }
}

void Som::check_input(const Eigen::VectorXd& x) const {
  if (x.size() != weights_.cols()) {
    throw std::invalid_argument("SOM input has " + std::to_string(x.size()) + " values, the map expects " +
                                std::to_string(weights_.cols()));
  }
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) {
      throw std::invalid_argument("SOM input[" + std::to_string(k) + "] is " + (std::isnan(x[k]) ? "NaN" : "infinite"));
    }
  }
}

void Som::distances_sq(const Eigen::VectorXd& x, Eigen::ArrayXd& out) const {
  out = (weights_.col(0).array() - x[0]).square();
  for (Eigen::Index k = 1; k < weights_.cols(); ++k) out += (weights_.col(k).array() - x[k]).square();
}

Eigen::VectorXd Som::distances(const Eigen::VectorXd& x) const {
  check_input(x);
  Eigen::ArrayXd d2;
  distances_sq(x, d2);
  return d2.sqrt().matrix();  // eq. 4-20
}

std::size_t Som::bmu(const Eigen::VectorXd& x) const {
  check_input(x);
  Eigen::ArrayXd d2;
  distances_sq(x, d2);
  Eigen::Index c = 0;
  d2.minCoeff(&c);  // eq. 4-21: first index of the minimum
  return static_cast<std::size_t>(c);
}

BestTwo Som::best_two(const Eigen::VectorXd& x) const {
  check_input(x);
  Eigen::ArrayXd d2;
  distances_sq(x, d2);
  BestTwo out;
  double best = std::numeric_limits<double>::infinity();
  double second = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < d2.size(); ++j) {
    const double d = d2[j];
    if (d < best) {
      second = best;
      out.second = out.first;
      best = d;
      out.first = static_cast<std::size_t>(j);
    } else if (d < second) {
      second = d;
      out.second = static_cast<std::size_t>(j);
    }
  }
  if (d2.size() == 1) out.second = out.first;
  out.first_distance = std::sqrt(best);
  return out;
}

void Som::update(const Eigen::VectorXd& x, std::size_t c, double eta, double sigma, double floor) {
  // eq. 2-12 is separable on both lattices: ||r_j - r_c||^2 = dx^2 + dy^2, so
  // h_jc = exp(-dy^2 / (2 sigma^2)) * exp(-dx^2 / (2 sigma^2)); one exp per row and per column.
  const std::size_t rows = grid_.rows();
  const std::size_t cols = grid_.cols();
  const Position pc = grid_.position(c);
  const double inv_two_sigma_sq = 1.0 / (2.0 * sigma * sigma);
  const bool hex = grid_.topology() == Topology::Hexagonal;

  // Plain buffers viewed through Eigen::Map (GCC 12 warns falsely on Eigen temporaries here).
  std::vector<double> col_even(cols);
  std::vector<double> col_odd(cols);
  std::vector<double> step(cols);
  double col_max = 0.0;
  for (std::size_t col = 0; col < cols; ++col) {
    const double dx_even = static_cast<double>(col) - pc.x;
    col_even[col] = std::exp(-dx_even * dx_even * inv_two_sigma_sq);
    const double dx_odd = dx_even + (hex ? 0.5 : 0.0);
    col_odd[col] = std::exp(-dx_odd * dx_odd * inv_two_sigma_sq);
    col_max = std::max({col_max, col_even[col], col_odd[col]});
  }

  const auto n_cols = static_cast<Eigen::Index>(cols);
  Eigen::Map<Eigen::ArrayXd> step_a(step.data(), n_cols);
  for (std::size_t row = 0; row < rows; ++row) {
    const double y = hex ? static_cast<double>(row) * kHexRowPitch : static_cast<double>(row);
    const double dy = y - pc.y;
    const double row_factor = eta * std::exp(-dy * dy * inv_two_sigma_sq);  // eta(t) * h, row part
    if (row_factor * col_max < floor) continue;
    const std::vector<double>& col_factor = (hex && row % 2 == 1) ? col_odd : col_even;
    step_a = row_factor * Eigen::Map<const Eigen::ArrayXd>(col_factor.data(), n_cols);  // eta(t) * h_jc(t)
    const auto first = static_cast<Eigen::Index>(row * cols);
    for (Eigen::Index k = 0; k < weights_.cols(); ++k) {
      auto w = weights_.col(k).segment(first, n_cols).array();
      w += step_a * (x[k] - w);  // eq. 2-18
    }
  }
}

}  // namespace conbe::som
