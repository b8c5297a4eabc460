// libFuzzer: any bytes given to the MCAP reader (scan and summary) give a result or an McapError,
// never a crash, a sanitizer report or an allocation beyond the input's claimed chunk limit.
#include "conbe/mcap/reader.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  conbe::mcap::ReaderOptions options;
  options.max_chunk_bytes = 16u << 20;  // bounded memory under the fuzzer's RSS limit
  const conbe::mcap::Reader reader(conbe::mcap::memory_source(std::vector<uint8_t>(data, data + size)), options);
  try {
    reader.scan([](const conbe::mcap::MessageView& m) { (void)m.data.size(); });
  } catch (const conbe::mcap::McapError&) {
  }
  (void)reader.scan(nullptr, conbe::mcap::ScanMode::Salvage);
  try {
    (void)reader.read_summary();
  } catch (const conbe::mcap::McapError&) {
  }
  return 0;
}
