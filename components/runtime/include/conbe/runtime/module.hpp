#pragma once
// Parts of a process that pull heavy libraries live in modules of conbe's own, loaded only when a
// process uses them (the eyes' windows, the image file codecs): linked in, their libraries are
// mapped into every process that links the part, used or not (docs/performance.md, memory).

#include <string>

namespace conbe::rt {

/// The entry point `symbol` of the module `file_name` in <the executable's folder>/../lib/conbe/
/// (build/lib/conbe/ for build/bin/ and build/tests/). The module stays loaded to the process's end.
/// Throws std::runtime_error naming the file and the loader's reason when it cannot be loaded.
[[nodiscard]] void* load_module_entry(const std::string& file_name, const char* symbol);

}  // namespace conbe::rt
