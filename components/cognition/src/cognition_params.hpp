#pragma once
// The parameters of conbe-cognition (and of conbe-som, which trains the same maps): declared once
// here, defaults in bringup/config/cognition.yaml. Part of the executables, not of the library.

#include "conbe/cognition/cognition.hpp"
#include "conbe/cognition/som_input.hpp"
#include "conbe/runtime/parameters.hpp"
#include "conbe/som/grid.hpp"

#include <string>

namespace conbe::cognition {

/// Declares every parameter (name, default, range, unit, thesis source).
void declare_cognition_parameters(rt::Parameters& params);

struct CognitionSettings {
  std::string behavior_patterns;   // resolved paths
  std::string emotion_patterns;
  std::string behavior_map_file;   // "" = train at start-up
  std::string emotion_map_file;
  MapConfig map;
  som::Adjacency te_adjacency = som::Adjacency::Lattice;
  double similarity_width = 0.2;
  InputRanges ranges;
};

/// Reads the loaded parameters; throws rt::ConfigError naming the parameter on a bad value.
[[nodiscard]] CognitionSettings read_cognition_settings(const rt::Parameters& params);

/// Loads both pattern files (PatternError names file and line).
[[nodiscard]] PatternSet load_behavior_patterns(const CognitionSettings& s);
[[nodiscard]] PatternSet load_emotion_patterns(const CognitionSettings& s);

/// Trains both maps, or loads them when map files are configured.
[[nodiscard]] Cognition make_cognition(const CognitionSettings& s);

}  // namespace conbe::cognition
