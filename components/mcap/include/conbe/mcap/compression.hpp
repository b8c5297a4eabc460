#pragma once
// Chunk compression: the well-known MCAP compressions "" (none), "zstd" (a zstd frame) and "lz4"
// (an LZ4 frame).

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::mcap {

enum class Compression { None, Zstd, Lz4 };

/// The Chunk record's compression field: "", "zstd", "lz4".
[[nodiscard]] const char* compression_field(Compression c);
/// The name on a command line: "none", "zstd", "lz4".
[[nodiscard]] const char* compression_name(Compression c);
/// From the Chunk field ("" / "zstd" / "lz4") or a command line ("none"); nothing if unknown.
[[nodiscard]] std::optional<Compression> parse_compression(const std::string& text);

class CompressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `level` is zstd's (1 fast .. 19 small); lz4 uses its default frame settings.
[[nodiscard]] std::vector<uint8_t> compress(Compression c, std::span<const uint8_t> data, int zstd_level);
/// The same into `buffer`, which keeps its size between calls (no reallocation or zeroing of a
/// buffer that is already large enough); returns how many of its bytes hold the result.
/// Compression::None copies nothing: the caller writes `data` itself.
size_t compress_into(Compression c, std::span<const uint8_t> data, int zstd_level, std::vector<uint8_t>& buffer);
/// Decompresses exactly `uncompressed_size_bytes`; throws CompressionError when the data is not a
/// valid frame of that algorithm or does not decompress to that size.
[[nodiscard]] std::vector<uint8_t> decompress(Compression c, std::span<const uint8_t> data,
                                              uint64_t uncompressed_size_bytes);

}  // namespace conbe::mcap
