#pragma once
// VisionConfig from YAML (the `vision:` block of bringup/config/vision.yaml), with errors that name the
// file, line and key (conbe::rt::ConfigError). Every key is optional; absent keys keep the thesis
// defaults of VisionConfig.

#include "conbe/runtime/config.hpp"
#include "conbe/vision/vision_config.hpp"

#include <string>

namespace conbe::vision {

/// Reads a `vision` block (a map; a null node gives the defaults).
[[nodiscard]] VisionConfig read_vision_config(const conbe::rt::ConfigNode& node);

/// Reads the `vision:` block of a file; an empty path gives the defaults.
[[nodiscard]] VisionConfig load_vision_config_file(const std::string& path);

}  // namespace conbe::vision
