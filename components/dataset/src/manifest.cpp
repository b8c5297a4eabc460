#include "conbe/dataset/manifest.hpp"

#include "conbe/runtime/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace conbe::dataset {

SourceKind CameraStream::kind() const {
  return source.find('%') != std::string::npos ? SourceKind::ImageSequence : SourceKind::Video;
}

int64_t CameraStream::stamp_ns(uint64_t seq) const {
  // Integer ns: exact for integer rates (30 Hz: seq * 1e9 / 30 rounded), no accumulated drift.
  return start_stamp_ns + static_cast<int64_t>(std::llround(static_cast<long double>(seq) * 1e9L / rate_hz));
}

std::string Manifest::path_of(const std::string& relative) const {
  const std::filesystem::path p(relative);
  return p.is_absolute() ? relative : (std::filesystem::path(folder) / p).string();
}

Manifest load_manifest(const std::string& path) {
  std::filesystem::path file(path);
  if (std::filesystem::is_directory(file)) file /= "manifest.yaml";
  if (!std::filesystem::exists(file)) throw conbe::rt::ConfigError(file.string() + ": no such dataset manifest");
  const auto root = conbe::rt::ConfigNode::load_file(file.string());
  if (!root.is_map()) root.fail("a dataset manifest must be a map (see docs/dataset.md)");
  root.expect_only({"format", "name", "description", "ground_truth", "cameras", "generator"});
  const auto format = root.get<std::string>("format");
  if (format != kManifestFormat) root.fail("format", "expected '" + std::string(kManifestFormat) + "', got '" + format + "'");

  Manifest m;
  m.folder = file.parent_path().string();
  if (m.folder.empty()) m.folder = ".";
  m.name = root.get_or<std::string>("name", file.parent_path().filename().string());
  m.description = root.get_or<std::string>("description", "");
  m.ground_truth = root.get_or<std::string>("ground_truth", "");
  if (!root.has("cameras")) root.fail("cameras", "missing: a dataset needs at least one camera");
  const auto cameras = root.child("cameras");
  const auto elements = cameras.elements();
  if (elements.empty()) cameras.fail("empty dataset: no cameras");
  for (const auto& c : elements) {
    c.expect_only({"name", "frame_id", "rate_hz", "start_stamp_ns", "width", "height", "frames", "source"});
    CameraStream s;
    s.name = c.get<std::string>("name");
    if (s.name.empty()) c.fail("name", "must not be empty");
    for (const auto& other : m.cameras)
      if (other.name == s.name) c.fail("name", "camera '" + s.name + "' appears twice");
    s.frame_id = c.get_or<std::string>("frame_id", s.name + "_camera");
    s.rate_hz = c.get_in("rate_hz", 0.001, 10000.0);
    s.start_stamp_ns = c.get_or<long>("start_stamp_ns", 0);
    if (s.start_stamp_ns < 0) c.fail("start_stamp_ns", "must be >= 0");
    s.width_px = static_cast<int>(c.has("width") ? c.get_in("width", 1, 100000) : 0);
    s.height_px = static_cast<int>(c.has("height") ? c.get_in("height", 1, 100000) : 0);
    s.frames = c.has("frames") ? static_cast<long>(c.get_in("frames", 0, 1e12)) : -1;
    s.source = c.get<std::string>("source");
    if (s.source.empty()) c.fail("source", "must name a video or an image pattern");
    m.cameras.push_back(s);
  }
  return m;
}

void save_manifest(const Manifest& manifest, const std::string& folder) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kManifestFormat;
  out << YAML::Key << "name" << YAML::Value << manifest.name;
  if (!manifest.description.empty()) out << YAML::Key << "description" << YAML::Value << manifest.description;
  if (!manifest.ground_truth.empty()) out << YAML::Key << "ground_truth" << YAML::Value << manifest.ground_truth;
  out << YAML::Key << "cameras" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : manifest.cameras) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << c.name;
    out << YAML::Key << "frame_id" << YAML::Value << c.frame_id;
    out << YAML::Key << "rate_hz" << YAML::Value << c.rate_hz;
    out << YAML::Key << "start_stamp_ns" << YAML::Value << c.start_stamp_ns;
    if (c.width_px > 0) out << YAML::Key << "width" << YAML::Value << c.width_px;
    if (c.height_px > 0) out << YAML::Key << "height" << YAML::Value << c.height_px;
    if (c.frames >= 0) out << YAML::Key << "frames" << YAML::Value << c.frames;
    out << YAML::Key << "source" << YAML::Value << c.source;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  const auto path = std::filesystem::path(folder) / "manifest.yaml";
  std::ofstream file(path);
  file << "# conbe dataset (docs/dataset.md)\n" << out.c_str() << "\n";
  if (!file) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace conbe::dataset
