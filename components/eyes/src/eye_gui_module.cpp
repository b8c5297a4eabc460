#include "eye_gui_module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace conbe::eyes {

std::unique_ptr<EyeGui> load_eye_gui() {
  const auto file = std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "lib" / "conbe" /
                    "libconbe_eyes_gui.so";
  // RTLD_NODELETE: never unmapped, so no handle to close (Qt registers exit handlers in it).
  void* module = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (module == nullptr) throw std::runtime_error("cannot load the eyes' windows and snapshots (" + file.string() + "): " + ::dlerror());
  auto* make = reinterpret_cast<MakeEyeGui*>(::dlsym(module, kMakeEyeGuiSymbol));
  if (make == nullptr) throw std::runtime_error(file.string() + " has no " + kMakeEyeGuiSymbol + ": " + ::dlerror());
  return make();
}

}  // namespace conbe::eyes
