#include "eye_gui_module.hpp"

#include "conbe/runtime/module.hpp"

namespace conbe::eyes {

std::unique_ptr<EyeGui> load_eye_gui() {
  auto* make = reinterpret_cast<MakeEyeGui*>(conbe::rt::load_module_entry("libconbe_eyes_gui.so", kMakeEyeGuiSymbol));
  return make();
}

}  // namespace conbe::eyes
