#include "conbe/som/grid.hpp"

#include <cmath>
#include <stdexcept>

namespace conbe::som {


const char* to_string(Topology topology) {
  return topology == Topology::Hexagonal ? "hexagonal" : "rectangular";
}

Topology topology_from_string(const std::string& text) {
  if (text == "rectangular") return Topology::Rectangular;
  if (text == "hexagonal") return Topology::Hexagonal;
  throw std::invalid_argument("unknown SOM topology '" + text + "' (expected rectangular or hexagonal)");
}

const char* to_string(Adjacency adjacency) { return adjacency == Adjacency::Moore ? "moore" : "lattice"; }

Adjacency adjacency_from_string(const std::string& text) {
  if (text == "lattice") return Adjacency::Lattice;
  if (text == "moore") return Adjacency::Moore;
  throw std::invalid_argument("unknown topographic-error adjacency '" + text + "' (expected lattice or moore)");
}

Grid::Grid(std::size_t rows, std::size_t cols, Topology topology) : rows_(rows), cols_(cols), topology_(topology) {
  if (rows == 0 || cols == 0) throw std::invalid_argument("SOM grid needs at least 1 row and 1 column");
}

Position Grid::position(std::size_t node) const {
  const auto r = static_cast<double>(row(node));
  const auto c = static_cast<double>(col(node));
  if (topology_ == Topology::Rectangular) return {c, r};
  const double shift = (row(node) % 2 == 1) ? 0.5 : 0.0;
  return {c + shift, r * kHexRowPitch};
}

double Grid::lateral_distance_sq(std::size_t a, std::size_t b) const {
  const Position pa = position(a);
  const Position pb = position(b);
  const double dx = pa.x - pb.x;
  const double dy = pa.y - pb.y;
  return dx * dx + dy * dy;  // ||r_j - r_c||^2 of (2-12)
}

bool Grid::adjacent(std::size_t a, std::size_t b, Adjacency adjacency) const {
  if (a == b) return false;
  const long dr = static_cast<long>(row(a)) - static_cast<long>(row(b));
  const long dc = static_cast<long>(col(a)) - static_cast<long>(col(b));
  if (std::labs(dr) > 1 || std::labs(dc) > 1) return false;
  if (topology_ == Topology::Rectangular) {
    if (adjacency == Adjacency::Moore) return true;
    return std::labs(dr) + std::labs(dc) == 1;
  }
  // Hexagonal: 6 neighbours at distance 1 (the others within the 3x3 block are at sqrt(7)/2 > 1).
  return std::abs(lateral_distance_sq(a, b) - 1.0) < 1e-9;
}

std::vector<std::size_t> Grid::neighbours(std::size_t node, Adjacency adjacency) const {
  std::vector<std::size_t> out;
  const std::size_t r = row(node);
  const std::size_t c = col(node);
  for (std::size_t rr = (r == 0 ? 0 : r - 1); rr <= r + 1 && rr < rows_; ++rr) {
    for (std::size_t cc = (c == 0 ? 0 : c - 1); cc <= c + 1 && cc < cols_; ++cc) {
      const std::size_t other = index(rr, cc);
      if (adjacent(node, other, adjacency)) out.push_back(other);
    }
  }
  return out;
}

}  // namespace conbe::som
