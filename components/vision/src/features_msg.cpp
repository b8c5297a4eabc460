#include "conbe/vision/features_msg.hpp"

namespace conbe::vision {
namespace {

void fill(const ClassFeatures& f, conbe_msgs::msg::ColorClass& out) {
  out.pixel_count(static_cast<uint32_t>(f.pixel_count));
  out.ratio(f.ratio);
  out.present(f.present);
  out.feeling_distance_cm(f.feeling_distance_cm);
  out.moved(f.moved);
  std::vector<conbe_msgs::msg::Blob> blobs;
  blobs.reserve(f.blobs.size());
  for (const Blob& b : f.blobs) {
    conbe_msgs::msg::Blob m;
    m.x(b.x_px);
    m.y(b.y_px);
    m.width(b.width_px);
    m.height(b.height_px);
    m.area_px(static_cast<uint32_t>(b.area_px));
    m.centroid_x(b.centroid_x_px);
    m.centroid_y(b.centroid_y_px);
    m.radius_px(b.radius_px);
    blobs.push_back(m);
  }
  out.blobs(std::move(blobs));
}

}  // namespace

void to_msg(const FrameFeatures& features, conbe_msgs::msg::Features& msg) {
  msg.width(static_cast<uint32_t>(features.width_px));
  msg.height(static_cast<uint32_t>(features.height_px));
  fill(features.of(ColorClass::Red), msg.red());
  fill(features.of(ColorClass::Flesh), msg.flesh());
  fill(features.of(ColorClass::Green), msg.green());
  fill(features.of(ColorClass::Blue), msg.blue());
}

}  // namespace conbe::vision
