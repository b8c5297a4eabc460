#include "cognition_params.hpp"

#include "conbe/runtime/config.hpp"

#include <stdexcept>

namespace conbe::cognition {

namespace {

Range read_range(const rt::Parameters& params, const std::string& name) {
  const auto& v = params.get_doubles(name);
  if (v.size() != 2) throw rt::ConfigError("parameter '" + name + "': expected [min, max], got " + std::to_string(v.size()) + " numbers");
  const Range r{v[0], v[1]};
  try {
    r.validate("parameter '" + name + "'");
  } catch (const std::invalid_argument& e) {
    throw rt::ConfigError(e.what());
  }
  return r;
}

}  // namespace

void declare_cognition_parameters(rt::Parameters& p) {
  const std::string data = CONBE_COGNITION_DATA_DIR;
  p.text("behavior_patterns", data + "/behavior_patterns.csv", "training patterns of the behavior map (Table A.1), CSV");
  p.text("emotion_patterns", data + "/emotion_patterns.csv", "training patterns of the emotion map (Table A.2), CSV");
  p.text("behavior_map_file", "", "a saved behavior map (conbe-som --save-behavior) to load instead of training; empty: train");
  p.text("emotion_map_file", "", "a saved emotion map to load instead of training; empty: train");
  p.integer("map_rows", 30, 2, 1000, "nodes", "SOM lattice rows (Table 4.4: 30 x 30)");
  p.integer("map_cols", 30, 2, 1000, "nodes", "SOM lattice columns (Table 4.4: 30 x 30)");
  p.text("topology", "rectangular", "SOM lattice: rectangular (Table 4.4) or hexagonal");
  p.integer("epochs", 200, 1, 1000000, "epochs", "T of Table 4.4 and (2-14), counted in epochs (each pattern once per epoch)");
  p.number("eta0", 0.08, 1e-6, 1.0, "", "initial learning rate eta_0 of (2-19), Table 4.4");
  p.number("sigma0", 15.0, 1.000001, 1000.0, "nodes", "initial neighbourhood radius sigma_0 of (2-13), Table 4.4");
  p.number("tau_epochs", 200.0, 1e-6, 1e9, "epochs", "time constant tau of (2-19); our choice tau = T");
  p.integer("seed", 1, 0, 9007199254740991.0, "", "training seed: the behavior map uses seed, the emotion map seed + 1");
  p.number("neighbourhood_floor", 0.0, 0.0, 1.0, "", "skip lattice rows whose eta*h of (2-18) is below this; 0 = exact (2-18)");
  p.text("te_adjacency", "lattice", "adjacency of the topographic error (2-21): lattice (4-neighbourhood; 6 on hexagonal) or moore (8)");
  p.number("similarity_width", 0.2, 1e-6, 10.0, "normalised input units",
           "rho of the node weights w_i(x) = exp(-||x - w_i||^2 / (2 rho^2)) averaged by (4-27, 4-28)");
  p.numbers("motivation_range", std::vector<double>{0.0, 3.0}, "",
            "|motivation| that maps to Moti_value 0..1 (4-26, Table 4.3); motivation = 2 x dopamine at rest (4-19)");
  p.numbers("motivation_slope_range", std::vector<double>{0.0, 50.0}, "1/s",
            "|d motivation / dt| that maps to Moti_slope_value 0..1 (4-26); Tables A.1/A.2 use <= 0.02");
  p.numbers("green_ratio_range", std::vector<double>{0.0, 0.6}, "pixel ratio",
            "green pixel ratio that maps to Green 0..1 (4-26); 0.54 = the ball held 10 cm from the hand camera (4-9)");
  p.numbers("blue_ratio_range", std::vector<double>{0.0, 0.4}, "pixel ratio",
            "blue pixel ratio that maps to Blue 0..1 (4-26); 0.31 = an object 15 cm from the hand camera (4-9)");
  p.number("flag_zero_band", 1e-6, 0.0, 1e3, "as the value",
           "|motivation| or |slope| up to this counts as zero, and zero as not negative (Moti_flag, Moti_slope_flag = 1; Table 4.3)");
  p.numbers("flesh_ratio_range", std::vector<double>{0.0, 0.5}, "pixel ratio", "flesh pixel ratio that maps to Flesh 0..1 (4-26)");
  p.text("features_topic", "features/hand", "colour features joined with motivation (the camera the dopamine chain follows)");
  p.text("motivation_topic", "motivation", "motivation (4-19), one per hand-camera frame");
  p.text("factors_topic", "factors", "output: factors (4-27, 4-28)");
  p.integer("max_pending_frames", 64, 1, 100000, "frames", "frames kept waiting for their partner in the exact join");
}

CognitionSettings read_cognition_settings(const rt::Parameters& p) {
  CognitionSettings s;
  s.behavior_patterns = p.get_path("behavior_patterns");
  s.emotion_patterns = p.get_path("emotion_patterns");
  s.behavior_map_file = p.get_path("behavior_map_file");
  s.emotion_map_file = p.get_path("emotion_map_file");
  if (s.behavior_map_file.empty() != s.emotion_map_file.empty())
    throw rt::ConfigError("parameters 'behavior_map_file' and 'emotion_map_file': give both or neither");
  s.map.rows = static_cast<std::size_t>(p.get_int("map_rows"));
  s.map.cols = static_cast<std::size_t>(p.get_int("map_cols"));
  try {
    s.map.topology = som::topology_from_string(p.get_string("topology"));
  } catch (const std::invalid_argument& e) {
    throw rt::ConfigError(std::string("parameter 'topology': ") + e.what());
  }
  try {
    s.te_adjacency = som::adjacency_from_string(p.get_string("te_adjacency"));
  } catch (const std::invalid_argument& e) {
    throw rt::ConfigError(std::string("parameter 'te_adjacency': ") + e.what());
  }
  s.map.schedule.epochs = static_cast<double>(p.get_int("epochs"));
  s.map.schedule.eta0 = p.get_double("eta0");
  s.map.schedule.sigma0 = p.get_double("sigma0");
  s.map.schedule.tau_epochs = p.get_double("tau_epochs");
  s.map.seed = static_cast<uint64_t>(p.get_int("seed"));
  s.map.neighbourhood_floor = p.get_double("neighbourhood_floor");
  s.similarity_width = p.get_double("similarity_width");
  s.ranges.motivation_abs = read_range(p, "motivation_range");
  s.ranges.slope_abs_per_s = read_range(p, "motivation_slope_range");
  s.ranges.green_ratio = read_range(p, "green_ratio_range");
  s.ranges.blue_ratio = read_range(p, "blue_ratio_range");
  s.ranges.flesh_ratio = read_range(p, "flesh_ratio_range");
  s.ranges.flag_zero_band = p.get_double("flag_zero_band");
  return s;
}

PatternSet load_behavior_patterns(const CognitionSettings& s) {
  const auto names = behavior_class_names();
  return load_patterns(s.behavior_patterns, names);
}

PatternSet load_emotion_patterns(const CognitionSettings& s) {
  const auto names = emotion_class_names();
  return load_patterns(s.emotion_patterns, names);
}

Cognition make_cognition(const CognitionSettings& s) {
  // A bad pattern or map file is a configuration error (exit 2), its message naming file and line.
  try {
    if (!s.behavior_map_file.empty()) {
      return Cognition(som::load_map(s.behavior_map_file), som::load_map(s.emotion_map_file), s.similarity_width);
    }
    return Cognition::train(load_behavior_patterns(s), load_emotion_patterns(s), s.map, s.similarity_width);
  } catch (const PatternError& e) {
    throw rt::ConfigError(e.what());
  } catch (const som::MapFileError& e) {
    throw rt::ConfigError(e.what());
  } catch (const std::invalid_argument& e) {
    throw rt::ConfigError(std::string("cognition maps: ") + e.what());
  }
}

}  // namespace conbe::cognition
