#pragma once
// Loads libconbe_eyes_gui.so (eye_gui.hpp) from beside the executable's folder: <bin>/../lib/conbe/.

#include "eye_gui.hpp"

#include <memory>

namespace conbe::eyes {

/// The module's EyeGui; std::runtime_error naming the file and dlerror() when it cannot be loaded.
/// The module stays loaded to the process's end (Qt's exit handlers are in it).
[[nodiscard]] std::unique_ptr<EyeGui> load_eye_gui();

}  // namespace conbe::eyes
