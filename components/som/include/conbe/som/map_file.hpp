#pragma once
// Saving and loading a trained map, versioned, bit for bit.
//
// Text format, version 1 (one item per line; names are single words):
//   conbe-som 1
//   topology rectangular|hexagonal
//   rows 30
//   cols 30
//   dim 7
//   features Moti_flag Moti_value ...       (dim names, or "features -" for none)
//   classes Neutral Hope ...                 (class names, or "classes -")
//   labels 0 0 1 ...                         (one class index per node, or "labels -")
//   weights
//   <one line per node, row-major: dim weights as C99 hex floats (%a), exact>
//   end
// A file of another version, or malformed in any way, is refused with "FILE:LINE: what".

#include "conbe/som/som.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::som {

constexpr int kMapFileVersion = 1;

struct SavedMap {
  Som som;
  std::vector<std::string> feature_names;  // empty or dim names
  std::vector<std::string> class_names;    // empty or the classes the labels index
  std::vector<int> labels;                 // empty or one per node
};

class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void save_map(const std::string& path, const SavedMap& map);
[[nodiscard]] SavedMap load_map(const std::string& path);

/// The same, to and from text ("origin" names the text in errors).
[[nodiscard]] std::string map_to_text(const SavedMap& map);
[[nodiscard]] SavedMap map_from_text(const std::string& text, const std::string& origin);

}  // namespace conbe::som
