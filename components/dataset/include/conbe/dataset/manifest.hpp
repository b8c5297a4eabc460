#pragma once
// The dataset format of docs/dataset.md: a folder with manifest.yaml, one frame source per camera
// (an MJPG .avi or a PNG sequence) and an optional ground-truth CSV.

#include <cstdint>
#include <string>
#include <vector>

namespace conbe::dataset {

enum class SourceKind { Video, ImageSequence };

struct CameraStream {
  std::string name;            // "head" or "hand": the camera, and the features/<name> topic
  std::string frame_id;        // header.frame_id of its frames ("head_camera")
  double rate_hz = 30.0;       // frame rate; frame k has stamp start_stamp_ns + round(k * 1e9 / rate_hz)
  int64_t start_stamp_ns = 0;  // dataset time of frame 0
  int width_px = 0;            // 0 when unknown
  int height_px = 0;
  long frames = -1;            // frame count; -1 when unknown (a video then ends where it ends)
  std::string source;          // relative to the manifest's folder: "hand.avi" or "hand/%05d.png"

  [[nodiscard]] SourceKind kind() const;
  /// eq.: start_stamp_ns + round(seq * 1e9 / rate_hz), in integer ns (no drift over long datasets).
  [[nodiscard]] int64_t stamp_ns(uint64_t seq) const;
};

struct Manifest {
  std::string name;
  std::string description;
  std::vector<CameraStream> cameras;
  std::string ground_truth;  // relative CSV path, "" when none
  std::string folder;        // where manifest.yaml is (set by load_manifest)

  [[nodiscard]] std::string path_of(const std::string& relative) const;
};

inline constexpr const char* kManifestFormat = "conbe-dataset/1";

/// Loads `path` (a manifest.yaml or the folder holding one). Throws conbe::rt::ConfigError naming
/// the file, line and key on a malformed manifest, and on an empty one (no cameras).
[[nodiscard]] Manifest load_manifest(const std::string& path);

/// Writes `manifest` to `folder`/manifest.yaml.
void save_manifest(const Manifest& manifest, const std::string& folder);

}  // namespace conbe::dataset
