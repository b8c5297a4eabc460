#include "conbe/vision/bounded_image.hpp"

#include "conbe/vision/image_codecs.hpp"
#include "conbe/vision/reduced_decode.hpp"

#include <array>
#include <cctype>
#include <fstream>
#include <sstream>
#include <vector>

namespace conbe::vision {
namespace {

uint32_t big_endian(const unsigned char* p, int n) {
  uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | p[i];
  return v;
}

int32_t little_endian32(const unsigned char* p) {
  return static_cast<int32_t>(static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
                              (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24));
}

std::optional<ImageSize> jpeg_size(std::ifstream& in) {
  // Segments after SOI: FF marker, 2-byte big-endian length (including itself); the frame header
  // (SOF0..SOF15 except DHT C4, JPG C8, DAC CC) holds precision, height, width.
  in.seekg(2);
  for (int segments = 0; segments < 10000 && in; ++segments) {
    int c = in.get();
    if (c != 0xFF) return std::nullopt;
    while (c == 0xFF) c = in.get();  // fill bytes
    if (c == EOF) return std::nullopt;
    const int marker = c;
    if (marker == 0xD8 || (marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) continue;  // no length
    unsigned char len_bytes[2];
    if (!in.read(reinterpret_cast<char*>(len_bytes), 2)) return std::nullopt;
    const uint32_t length = big_endian(len_bytes, 2);
    if (length < 2) return std::nullopt;
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      unsigned char h[5];
      if (length < 7 || !in.read(reinterpret_cast<char*>(h), 5)) return std::nullopt;
      return ImageSize{big_endian(h + 3, 2), big_endian(h + 1, 2)};
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end or scan data before any frame header
    in.seekg(static_cast<std::streamoff>(length - 2), std::ios::cur);
  }
  return std::nullopt;
}

std::optional<ImageSize> pnm_size(std::ifstream& in) {
  // "P1".."P6", then width and height as decimal text; '#' starts a comment to the end of the line.
  in.seekg(2);
  std::array<int64_t, 2> v{};
  for (int64_t& value : v) {
    int c = in.get();
    while (c != EOF && (std::isspace(c) || c == '#')) {
      if (c == '#')
        while (c != EOF && c != '\n') c = in.get();
      c = in.get();
    }
    if (c == EOF || !std::isdigit(c)) return std::nullopt;
    value = 0;
    for (int digits = 0; c != EOF && std::isdigit(c) && digits < 12; ++digits, c = in.get()) value = value * 10 + (c - '0');
  }
  return ImageSize{v[0], v[1]};
}

bool is_jpeg(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return in.get() == 0xFF && in.get() == 0xD8;
}

}  // namespace

std::optional<ImageSize> read_image_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::array<unsigned char, 26> h{};
  in.read(reinterpret_cast<char*>(h.data()), h.size());
  const auto got = in.gcount();
  in.clear();
  static constexpr unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (got >= 24 && std::equal(kPng, kPng + 8, h.begin()) && std::equal(h.begin() + 12, h.begin() + 16, "IHDR"))
    return ImageSize{big_endian(h.data() + 16, 4), big_endian(h.data() + 20, 4)};
  if (got >= 4 && h[0] == 0xFF && h[1] == 0xD8) return jpeg_size(in);
  if (got >= 26 && h[0] == 'B' && h[1] == 'M') {
    const int64_t height = little_endian32(h.data() + 22);
    return ImageSize{little_endian32(h.data() + 18), height < 0 ? -height : height};  // negative: top-down rows
  }
  if (got >= 3 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6') return pnm_size(in);
  return std::nullopt;
}

BoundedImage read_bounded_image(const std::string& path, int64_t max_pixels, std::optional<ImageSize> working) {
  BoundedImage out;
  out.size = read_image_size(path);
  auto too_large = [&](const ImageSize& s) {
    if (s.width_px <= 0 || s.height_px <= 0 || s.width_px * s.height_px <= max_pixels) return false;
    std::ostringstream msg;
    msg << s.width_px << "x" << s.height_px << " pixels, above the limit of " << max_pixels << ": not decoded";
    out.status = ImageReadStatus::TooLarge;
    out.problem = msg.str();
    return true;
  };
  if (out.size && too_large(*out.size)) return out;
  if (working && out.size && is_jpeg(path)) out.scale_denominator = jpeg_scale_denominator(*out.size, *working);
  out.bgr = image_codecs().read(path, color_decode_flag(out.scale_denominator));
  if (out.bgr.empty()) {
    out.status = ImageReadStatus::Unreadable;
    out.problem = "does not decode as an image";
    return out;
  }
  // A format without a header we read: checked after decoding (bounded by OpenCV's own limit).
  if (!out.size && too_large(ImageSize{out.bgr.cols, out.bgr.rows})) {
    out.bgr.release();
    return out;
  }
  out.status = ImageReadStatus::Ok;
  return out;
}

}  // namespace conbe::vision
