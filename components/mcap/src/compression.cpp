#include "conbe/mcap/compression.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <memory>

namespace conbe::mcap {

const char* compression_field(Compression c) {
  switch (c) {
    case Compression::None: return "";
    case Compression::Zstd: return "zstd";
    case Compression::Lz4: return "lz4";
  }
  return "";
}

const char* compression_name(Compression c) {
  return c == Compression::None ? "none" : compression_field(c);
}

std::optional<Compression> parse_compression(const std::string& text) {
  if (text.empty() || text == "none") return Compression::None;
  if (text == "zstd") return Compression::Zstd;
  if (text == "lz4") return Compression::Lz4;
  return std::nullopt;
}

namespace {

std::vector<uint8_t> zstd_compress(std::span<const uint8_t> data, int level) {
  std::vector<uint8_t> out(ZSTD_compressBound(data.size()));
  const size_t n = ZSTD_compress(out.data(), out.size(), data.data(), data.size(), level);
  if (ZSTD_isError(n)) throw CompressionError(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<uint8_t> zstd_decompress(std::span<const uint8_t> data, uint64_t size) {
  // The frame says its size (conbe's writer and rosbag2's do): check it before allocating.
  const unsigned long long framed = ZSTD_getFrameContentSize(data.data(), data.size());
  if (framed == ZSTD_CONTENTSIZE_ERROR) throw CompressionError("zstd: not a zstd frame");
  if (framed != ZSTD_CONTENTSIZE_UNKNOWN && framed != size)
    throw CompressionError("zstd: the frame holds " + std::to_string(framed) + " bytes, the chunk says " + std::to_string(size));
  std::vector<uint8_t> out(size);
  const size_t n = ZSTD_decompress(out.data(), out.size(), data.data(), data.size());
  if (ZSTD_isError(n)) throw CompressionError(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (n != size)
    throw CompressionError("zstd: decompressed to " + std::to_string(n) + " bytes, the chunk says " + std::to_string(size));
  return out;
}

struct Lz4Decompressor {
  LZ4F_dctx* ctx = nullptr;
  Lz4Decompressor() {
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) throw CompressionError("lz4: no context");
  }
  ~Lz4Decompressor() { LZ4F_freeDecompressionContext(ctx); }
  Lz4Decompressor(const Lz4Decompressor&) = delete;
  Lz4Decompressor& operator=(const Lz4Decompressor&) = delete;
};

std::vector<uint8_t> lz4_compress(std::span<const uint8_t> data) {
  std::vector<uint8_t> out(LZ4F_compressFrameBound(data.size(), nullptr));
  const size_t n = LZ4F_compressFrame(out.data(), out.size(), data.data(), data.size(), nullptr);
  if (LZ4F_isError(n)) throw CompressionError(std::string("lz4: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

std::vector<uint8_t> lz4_decompress(std::span<const uint8_t> data, uint64_t size) {
  Lz4Decompressor d;
  std::vector<uint8_t> out(size);
  size_t in_pos = 0, out_pos = 0;
  bool complete = false;
  while (in_pos < data.size()) {
    size_t in_n = data.size() - in_pos, out_n = out.size() - out_pos;
    const size_t hint = LZ4F_decompress(d.ctx, out.data() + out_pos, &out_n, data.data() + in_pos, &in_n, nullptr);
    if (LZ4F_isError(hint)) throw CompressionError(std::string("lz4: ") + LZ4F_getErrorName(hint));
    in_pos += in_n;
    out_pos += out_n;
    if (hint == 0) {  // the frame is complete
      complete = true;
      break;
    }
    if (in_n == 0 && out_n == 0)
      throw CompressionError("lz4: the frame decompresses to more than the chunk's " + std::to_string(size) + " bytes");
  }
  if (!complete) throw CompressionError("lz4: the frame ends early (truncated)");
  if (out_pos != size || in_pos != data.size())
    throw CompressionError("lz4: decompressed to " + std::to_string(out_pos) + " bytes (of " + std::to_string(in_pos) +
                           " input bytes), the chunk says " + std::to_string(size) + " from " + std::to_string(data.size()));
  return out;
}

}  // namespace

size_t compress_into(Compression c, std::span<const uint8_t> data, int zstd_level, std::vector<uint8_t>& buffer) {
  if (c == Compression::None) return 0;
  const size_t bound = c == Compression::Zstd ? ZSTD_compressBound(data.size()) : LZ4F_compressFrameBound(data.size(), nullptr);
  if (buffer.size() < bound) buffer.resize(bound);
  const size_t n = c == Compression::Zstd
                       ? ZSTD_compress(buffer.data(), buffer.size(), data.data(), data.size(), zstd_level)
                       : LZ4F_compressFrame(buffer.data(), buffer.size(), data.data(), data.size(), nullptr);
  if (c == Compression::Zstd && ZSTD_isError(n)) throw CompressionError(std::string("zstd: ") + ZSTD_getErrorName(n));
  if (c == Compression::Lz4 && LZ4F_isError(n)) throw CompressionError(std::string("lz4: ") + LZ4F_getErrorName(n));
  return n;
}

std::vector<uint8_t> compress(Compression c, std::span<const uint8_t> data, int zstd_level) {
  switch (c) {
    case Compression::Zstd: return zstd_compress(data, zstd_level);
    case Compression::Lz4: return lz4_compress(data);
    case Compression::None: break;
  }
  return {data.begin(), data.end()};
}

std::vector<uint8_t> decompress(Compression c, std::span<const uint8_t> data, uint64_t uncompressed_size_bytes) {
  switch (c) {
    case Compression::Zstd: return zstd_decompress(data, uncompressed_size_bytes);
    case Compression::Lz4: return lz4_decompress(data, uncompressed_size_bytes);
    case Compression::None: break;
  }
  if (data.size() != uncompressed_size_bytes)
    throw CompressionError("uncompressed chunk of " + std::to_string(data.size()) + " bytes, the chunk says " +
                           std::to_string(uncompressed_size_bytes));
  return {data.begin(), data.end()};
}

}  // namespace conbe::mcap
