#pragma once
// The recognition chain of thesis §4.1 in one process, for tests (no DDS): generated hand-camera
// scenes -> vision -> dopamine -> motivation, frame by frame at 30 fps.

#include "conbe/dopamine/dopamine_model.hpp"
#include "conbe/motivation/motivation_model.hpp"
#include "conbe/vision/feature_extractor.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace conbe::testing {

struct ChainFrame {
  std::string phase;  // the generator's ground-truth phase
  int64_t stamp_ns = 0;
  vision::FrameFeatures features;
  dopamine::DopamineOutput dopamine;
  motivation::MotivationOutput motivation;
};

/// `frames` hand-camera frames of the generated scenario `condition` (1 or 2, 20 s), rendered at
/// 320x240 (a quarter of the pixels keeps tests fast; the vision resizes to 80x60 anyway).
[[nodiscard]] std::vector<ChainFrame> run_recognition_chain(int condition, uint64_t frames = 600);

}  // namespace conbe::testing
