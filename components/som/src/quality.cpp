#include "conbe/som/quality.hpp"

#include <stdexcept>

namespace conbe::som {

namespace {
void require_rows(const Eigen::MatrixXd& data) {
  if (data.rows() == 0) throw std::invalid_argument("SOM quality measures need at least one pattern");
}
}  // namespace

double quantization_error(const Som& som, const Eigen::MatrixXd& data) {
  require_rows(data);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < data.rows(); ++i) {
    const Eigen::VectorXd x = data.row(i).transpose();
    sum += som.best_two(x).first_distance;  // ||x_i - w_c||
  }
  return sum / static_cast<double>(data.rows());  // eq. 2-20
}

double topographic_error(const Som& som, const Eigen::MatrixXd& data, Adjacency adjacency) {
  require_rows(data);
  std::size_t not_adjacent = 0;
  for (Eigen::Index i = 0; i < data.rows(); ++i) {
    const Eigen::VectorXd x = data.row(i).transpose();
    const BestTwo b = som.best_two(x);
    if (som.size() > 1 && !som.grid().adjacent(b.first, b.second, adjacency)) ++not_adjacent;  // u(x_i)
  }
  return static_cast<double>(not_adjacent) / static_cast<double>(data.rows());  // eq. 2-21
}

Eigen::VectorXd u_matrix(const Som& som, Adjacency adjacency) {
  const auto n = static_cast<Eigen::Index>(som.size());
  Eigen::VectorXd out = Eigen::VectorXd::Zero(n);
  const Eigen::MatrixXd& w = som.weights();
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto neighbours = som.grid().neighbours(static_cast<std::size_t>(j), adjacency);
    if (neighbours.empty()) continue;
    double sum = 0.0;
    for (const std::size_t m : neighbours) sum += (w.row(j) - w.row(static_cast<Eigen::Index>(m))).norm();
    out[j] = sum / static_cast<double>(neighbours.size());
  }
  return out;
}

std::vector<std::size_t> hit_counts(const Som& som, const Eigen::MatrixXd& data) {
  std::vector<std::size_t> hits(som.size(), 0);
  for (Eigen::Index i = 0; i < data.rows(); ++i) ++hits[som.bmu(data.row(i).transpose())];
  return hits;
}

}  // namespace conbe::som
