#include "conbe/vision/image_codecs.hpp"

#include "conbe/runtime/module.hpp"

namespace conbe::vision {

const ImageCodecs& image_codecs() {
  // Once per process, as the module it names is mapped once per process (and never unmapped).
  static const ImageCodecs& codecs =
      reinterpret_cast<ImageCodecsEntry*>(conbe::rt::load_module_entry("libconbe_image_codecs.so", kImageCodecsSymbol))();
  return codecs;
}

}  // namespace conbe::vision
