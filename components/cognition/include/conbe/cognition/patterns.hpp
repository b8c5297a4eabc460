#pragma once
// Training patterns of the two maps (thesis Appendix A, Tables A.1 and A.2), read from CSV.
//
// File format (data/behavior_patterns.csv, data/emotion_patterns.csv):
//   # comment lines and blank lines are ignored
//   class,Moti_flag,Moti_value,Moti_slope_flag,Moti_slope_value,Green,Blue,Flesh   <- header, exactly
//   LookAroundGreen,1,0.01,1,0.001,0.05,0.001,0.01                                <- one row per class
// Every class of the map appears exactly once, in any order; every value is a finite number in
// [0, 1] (the inputs are normalised, Table 4.3). Anything else is refused with "FILE:LINE: what".

#include <Eigen/Core>

#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace conbe::cognition {

class PatternError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PatternSet {
  std::vector<std::string> class_names;  // in the order asked for (the enum order)
  Eigen::MatrixXd values;                // classes x 7: row i is the pattern of class_names[i]
};

/// Reads `path`; `classes` are the class names the map must have, in the order wanted.
[[nodiscard]] PatternSet load_patterns(const std::string& path, std::span<const std::string_view> classes);
/// The same from text; `origin` stands for the file name in errors.
[[nodiscard]] PatternSet parse_patterns(const std::string& text, const std::string& origin,
                                        std::span<const std::string_view> classes);

}  // namespace conbe::cognition
