#include "conbe/dataset/generator.hpp"

#include "conbe/dataset/scene_renderer.hpp"

#include <cmath>
#include <sstream>

namespace conbe::dataset {

long generate_dataset(const ScenarioOptions& options, const std::string& folder, const std::string& name,
                      FrameFormat format) {
  check(options);
  DatasetWriter writer(folder, name, format);
  std::ostringstream d;
  if (options.scenario.empty()) {
    d << "synthetic condition " << options.condition << " (thesis experiment " << (options.condition == 1 ? "I" : "II") << ")";
  } else {
    d << "synthetic scenario " << options.scenario << " (issue 12)";
  }
  d << ", seed " << options.seed << ", noise " << options.noise_sigma << ", lighting " << options.lighting_amplitude
    << ", distractors " << (options.distractors ? "on" : "off") << ", blur " << options.blur_sigma_px << ", ball scale "
    << options.ball_scale << ", occlusion " << options.occlusion;
  writer.set_description(d.str());
  const long frames = std::lround(std::floor(options.duration_s * options.rate_hz));
  for (const char* camera : {"head", "hand"})
    writer.add_camera(camera, std::string(camera) + "_camera", options.rate_hz, options.start_stamp_ns, options.width_px,
                      options.height_px);
  CameraStream timing;
  timing.rate_hz = options.rate_hz;
  timing.start_stamp_ns = options.start_stamp_ns;
  for (long k = 0; k < frames; ++k) {
    const auto seq = static_cast<uint64_t>(k);
    for (const char* camera : {"head", "hand"}) {
      const RenderedFrame f = render_frame(options, camera, seq);
      writer.write(camera, f.bgr);
      writer.add_truth(truth_of(f, camera, seq, timing.stamp_ns(seq), 80));
    }
  }
  writer.finish();
  return frames;
}

}  // namespace conbe::dataset
