#pragma once
// The output layer of a SOM: a rows x cols lattice of nodes, rectangular or hexagonal.
//
// Node index j = row * cols + col (row-major), so one lattice row is a contiguous range of nodes.
// Positions r_j of (2-12) are measured in the lattice, one unit between neighbouring nodes:
//   rectangular: (x, y) = (col, row)
//   hexagonal:   (x, y) = (col + 0.5 * (row odd), row * sqrt(3) / 2)   (odd rows shifted right)
// so every node of a hexagonal lattice has its 6 neighbours at distance exactly 1.

#include <cstddef>
#include <string>
#include <vector>

namespace conbe::som {

enum class Topology { Rectangular, Hexagonal };

/// Row pitch of the hexagonal lattice, sqrt(3) / 2 (neighbouring nodes at distance 1).
inline constexpr double kHexRowPitch = 0.86602540378443864676;

/// Which nodes count as adjacent for the topographic error (2-21).
///   Lattice: nodes at lattice distance 1 (4-neighbourhood on rectangular, 6 on hexagonal). Default.
///   Moore:   rectangular 8-neighbourhood (diagonals too); on hexagonal the same as Lattice.
enum class Adjacency { Lattice, Moore };

[[nodiscard]] const char* to_string(Topology topology);
[[nodiscard]] Topology topology_from_string(const std::string& text);  // "rectangular" | "hexagonal"
[[nodiscard]] const char* to_string(Adjacency adjacency);
[[nodiscard]] Adjacency adjacency_from_string(const std::string& text);  // "lattice" | "moore"

struct Position {
  double x = 0.0;
  double y = 0.0;
};

class Grid {
 public:
  /// rows, cols >= 1; throws std::invalid_argument otherwise.
  Grid(std::size_t rows, std::size_t cols, Topology topology = Topology::Rectangular);

  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] std::size_t cols() const { return cols_; }
  [[nodiscard]] std::size_t size() const { return rows_ * cols_; }
  [[nodiscard]] Topology topology() const { return topology_; }

  [[nodiscard]] std::size_t index(std::size_t row, std::size_t col) const { return row * cols_ + col; }
  [[nodiscard]] std::size_t row(std::size_t node) const { return node / cols_; }
  [[nodiscard]] std::size_t col(std::size_t node) const { return node % cols_; }

  /// r_j of (2-12).
  [[nodiscard]] Position position(std::size_t node) const;
  /// ||r_a - r_b||^2 of (2-12).
  [[nodiscard]] double lateral_distance_sq(std::size_t a, std::size_t b) const;
  /// Whether a and b are adjacent for the topographic error (2-21); a node is not adjacent to itself.
  [[nodiscard]] bool adjacent(std::size_t a, std::size_t b, Adjacency adjacency = Adjacency::Lattice) const;
  /// The nodes adjacent to `node`, in increasing index order.
  [[nodiscard]] std::vector<std::size_t> neighbours(std::size_t node, Adjacency adjacency = Adjacency::Lattice) const;

  friend bool operator==(const Grid&, const Grid&) = default;

 private:
  std::size_t rows_;
  std::size_t cols_;
  Topology topology_;
};

}  // namespace conbe::som
