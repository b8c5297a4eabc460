#include "conbe/runtime/module.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

namespace conbe::rt {

void* load_module_entry(const std::string& file_name, const char* symbol) {
  const auto file = std::filesystem::read_symlink("/proc/self/exe").parent_path().parent_path() / "lib" / "conbe" / file_name;
  // RTLD_NODELETE: never unmapped, so no handle to close (Qt registers exit handlers in the eyes').
  void* module = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (module == nullptr) throw std::runtime_error("cannot load " + file.string() + ": " + ::dlerror());
  void* entry = ::dlsym(module, symbol);
  if (entry == nullptr) throw std::runtime_error(file.string() + " has no " + symbol + ": " + ::dlerror());
  return entry;
}

}  // namespace conbe::rt
