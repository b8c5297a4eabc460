#include "conbe/vision/vision_config_yaml.hpp"

namespace conbe::vision {
namespace {

void read_threshold(const conbe::rt::ConfigNode& node, HsvThreshold& t) {
  node.expect_only({"hue_min_deg", "hue_max_deg", "saturation_min_pct", "value_min_pct"});
  if (node.has("hue_min_deg")) t.hue_min_deg = node.get_in("hue_min_deg", 0.0, 360.0);
  if (node.has("hue_max_deg")) t.hue_max_deg = node.get_in("hue_max_deg", 0.0, 360.0);
  if (node.has("saturation_min_pct")) t.saturation_min_pct = node.get_in("saturation_min_pct", 0.0, 100.0);
  if (node.has("value_min_pct")) t.value_min_pct = node.get_in("value_min_pct", 0.0, 100.0);
}

}  // namespace

VisionConfig read_vision_config(const conbe::rt::ConfigNode& node) {
  VisionConfig c;
  if (node.is_null()) return c;
  if (!node.is_map()) node.fail("expected a map of vision settings");
  node.expect_only({"width_px", "height_px", "min_blob_area_px", "max_blobs", "moved_threshold_px", "opening_px", "opened_classes", "circle_fill_max", "classes",
                    "feeling_distance"});
  if (node.has("width_px")) c.width_px = static_cast<int>(node.get_in("width_px", 8, 4096));
  if (node.has("height_px")) c.height_px = static_cast<int>(node.get_in("height_px", 6, 4096));
  if (node.has("min_blob_area_px")) c.min_blob_area_px = static_cast<int>(node.get_in("min_blob_area_px", 1, 1e7));
  if (node.has("opening_px")) c.opening_px = static_cast<int>(node.get_in("opening_px", 1, 15));
  if (node.has("opened_classes")) {
    c.opened.fill(false);
    for (const auto& e : node.child("opened_classes").elements()) {
      const auto class_name = e.as<std::string>();
      bool known = false;
      for (ColorClass cc : kAllColorClasses) {
        if (name(cc) == class_name) {
          c.opened[index(cc)] = true;
          known = true;
        }
      }
      if (!known) e.fail("unknown colour class '" + class_name + "' (red, flesh, green, blue)");
    }
  }
  if (node.has("circle_fill_max")) c.circle_fill_max = node.get_in("circle_fill_max", 0.0, 1.0);
  if (node.has("max_blobs")) c.max_blobs = static_cast<int>(node.get_in("max_blobs", 1, 8));
  if (node.has("moved_threshold_px")) c.moved_threshold_px = node.get_in("moved_threshold_px", 0.0, 1e4);
  if (node.has("classes")) {
    const auto classes = node.child("classes");
    classes.expect_only({"red", "flesh", "green", "blue"});
    for (ColorClass cc : kAllColorClasses) {
      const std::string key(name(cc));
      if (classes.has(key)) read_threshold(classes.child(key), c.thresholds[index(cc)]);
    }
  }
  if (node.has("feeling_distance")) {
    const auto fd = node.child("feeling_distance");
    fd.expect_only({"calibration_width_px", "calibration_height_px", "far_scale_px", "far_rate_per_cm",
                    "near_scale_px", "near_rate_per_cm", "split_px"});
    auto& f = c.feeling_distance;
    if (fd.has("calibration_width_px")) f.calibration_width_px = static_cast<int>(fd.get_in("calibration_width_px", 1, 4096));
    if (fd.has("calibration_height_px")) f.calibration_height_px = static_cast<int>(fd.get_in("calibration_height_px", 1, 4096));
    if (fd.has("far_scale_px")) f.far_scale_px = fd.get_in("far_scale_px", 1e-9, 1e9);
    if (fd.has("far_rate_per_cm")) f.far_rate_per_cm = fd.get_in("far_rate_per_cm", 1e-9, 1e3);
    if (fd.has("near_scale_px")) f.near_scale_px = fd.get_in("near_scale_px", 1e-9, 1e9);
    if (fd.has("near_rate_per_cm")) f.near_rate_per_cm = fd.get_in("near_rate_per_cm", 1e-9, 1e3);
    if (fd.has("split_px")) f.split_px = fd.get_in("split_px", 0.0, 1e9);
  }
  return c;
}

VisionConfig load_vision_config_file(const std::string& path) {
  if (path.empty()) return {};
  const auto root = conbe::rt::ConfigNode::load_file(path);
  root.expect_only({"vision"});
  return root.has("vision") ? read_vision_config(root.child("vision")) : VisionConfig{};
}

}  // namespace conbe::vision
