#pragma once
// JSON form of FrameFeatures (one line per image in conbe-vision's output).

#include "conbe/vision/frame_features.hpp"

#include <nlohmann/json.hpp>

namespace conbe::vision {

[[nodiscard]] nlohmann::json to_json(const FrameFeatures& features);

}  // namespace conbe::vision
