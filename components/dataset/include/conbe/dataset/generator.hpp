#pragma once
// conbe-dataset's engine: renders a whole scenario for both cameras into a dataset folder.

#include "conbe/dataset/dataset_writer.hpp"
#include "conbe/dataset/scenario.hpp"

#include <string>

namespace conbe::dataset {

/// Renders `options` into `folder` (manifest.yaml, head/hand frames, truth.csv). Returns the number
/// of frames per camera.
long generate_dataset(const ScenarioOptions& options, const std::string& folder, const std::string& name,
                      FrameFormat format);

}  // namespace conbe::dataset
