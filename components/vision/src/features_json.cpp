#include "conbe/vision/features_json.hpp"

#include <string>

namespace conbe::vision {

nlohmann::json to_json(const FrameFeatures& features) {
  nlohmann::json out;
  out["width_px"] = features.width_px;
  out["height_px"] = features.height_px;
  for (ColorClass c : kAllColorClasses) {
    const ClassFeatures& f = features.of(c);
    nlohmann::json j;
    j["pixel_count"] = f.pixel_count;
    j["ratio"] = f.ratio;
    j["present"] = f.present;
    j["feeling_distance_cm"] = f.feeling_distance_cm;
    j["moved"] = f.moved;
    j["blobs"] = nlohmann::json::array();
    for (const Blob& b : f.blobs) {
      j["blobs"].push_back({{"x_px", b.x_px}, {"y_px", b.y_px}, {"width_px", b.width_px}, {"height_px", b.height_px},
                            {"area_px", b.area_px}, {"centroid_x_px", b.centroid_x_px},
                            {"centroid_y_px", b.centroid_y_px}, {"radius_px", b.radius_px}});
    }
    out[std::string(name(c))] = j;
  }
  return out;
}

}  // namespace conbe::vision
