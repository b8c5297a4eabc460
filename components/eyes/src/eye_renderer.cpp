#include "conbe/eyes/eye_renderer.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

namespace conbe::eyes {

namespace {
double finite_or(double v, double fallback) { return std::isfinite(v) ? v : fallback; }
}  // namespace

EyeRenderer::EyeRenderer(int width_px, int height_px) : width_px_(width_px), height_px_(height_px) {
  assert(width_px > 0 && height_px > 0);
}

cv::Mat EyeRenderer::render(Side side, const EyesPose& pose) const {
  const EyeStyle s = style_for(pose.emotion);
  const double w = width_px_;
  const double h = height_px_;
  const cv::Point2d c(w / 2.0, h / 2.0);
  const double a = 0.42 * w;                              // the eye's half width
  const double b = std::min(0.45 * h, a * s.eye_height);  // its half height
  const double blink = std::clamp(finite_or(pose.blink, 0.0), 0.0, 1.0);
  const double gx = std::clamp(finite_or(pose.gaze.x, 0.0), -1.0, 1.0);
  const double gy = std::clamp(finite_or(pose.gaze.y, 0.0) + s.gaze_bias_y, -1.0, 1.0);
  constexpr int kShift = 4;  // sub-pixel drawing
  const auto P = [](double x, double y) { return cv::Point(cvRound(x * (1 << kShift)), cvRound(y * (1 << kShift))); };

  cv::Mat face(height_px_, width_px_, CV_8UC3, s.background_bgr);
  // Sclera, iris, pupil and a highlight, drawn on the eye layer and cut to the eye's outline.
  cv::Mat eye(height_px_, width_px_, CV_8UC3, s.sclera_bgr);
  const double r_iris = s.iris_radius * w;
  const cv::Point2d iris(c.x + gx * std::max(0.0, a - r_iris) * 0.8, c.y + gy * std::max(0.0, b - 0.5 * r_iris) * 0.8);
  cv::circle(eye, P(iris.x, iris.y), cvRound(r_iris * (1 << kShift)), s.iris_bgr, cv::FILLED, cv::LINE_AA, kShift);
  cv::circle(eye, P(iris.x, iris.y), cvRound(r_iris * (1 << kShift)), s.iris_bgr * 0.6, std::max(1, width_px_ / 80),
             cv::LINE_AA, kShift);
  cv::circle(eye, P(iris.x, iris.y), cvRound(r_iris * s.pupil_ratio * (1 << kShift)), cv::Scalar(15, 15, 15), cv::FILLED,
             cv::LINE_AA, kShift);
  cv::circle(eye, P(iris.x - 0.35 * r_iris, iris.y - 0.35 * r_iris), cvRound(0.18 * r_iris * (1 << kShift)),
             cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA, kShift);
  cv::Mat mask(height_px_, width_px_, CV_8UC1, cv::Scalar(0));
  cv::ellipse(mask, P(c.x, c.y), cv::Size(cvRound(a * (1 << kShift)), cvRound(b * (1 << kShift))), 0, 0, 360,
              cv::Scalar(255), cv::FILLED, cv::LINE_AA, kShift);
  eye.copyTo(face, mask);

  // The lids, in the face's colour. The inner corner (toward the nose) of the robot's left eye is on
  // the viewer's left of its LCD, of the right eye on the viewer's right.
  const double inner_x = side == Side::Left ? 0.0 : w;
  const double cover = std::clamp(s.upper_lid + blink * (1.0 - s.upper_lid), 0.0, 1.0);
  const double slant = s.upper_slant * (1.0 - blink);
  const double mid_y = (c.y - b) + cover * 2.0 * b;
  constexpr int kSteps = 32;
  std::vector<cv::Point> upper{P(w, -1), P(0, -1)};
  std::vector<cv::Point> edge;
  for (int i = 0; i <= kSteps; ++i) {
    const double x = w * i / kSteps;
    const double u = std::clamp((x - c.x) / a, -1.0, 1.0);
    const double toward_inner = 1.0 - std::abs(x - inner_x) / w;  // 1 at the inner corner, 0 at the outer
    const double y = mid_y - slant * b * (2.0 * toward_inner - 1.0) - 0.25 * b * (1.0 - cover) * (1.0 - u * u);
    edge.push_back(P(x, y));
  }
  upper.insert(upper.end(), edge.begin(), edge.end());
  cv::fillPoly(face, std::vector<std::vector<cv::Point>>{upper}, s.background_bgr, cv::LINE_AA, kShift);
  cv::polylines(face, std::vector<std::vector<cv::Point>>{edge}, false, s.background_bgr * 0.5,
                std::max(2, width_px_ / 40), cv::LINE_AA, kShift);
  if (s.lower_lid > 0.0) {
    std::vector<cv::Point> lower{P(w, h + 1), P(0, h + 1)};
    std::vector<cv::Point> lower_edge;
    for (int i = 0; i <= kSteps; ++i) {
      const double x = w * i / kSteps;
      const double u = std::clamp((x - c.x) / a, -1.0, 1.0);
      lower_edge.push_back(P(x, (c.y + b) - s.lower_lid * 2.0 * b * (1.0 - 0.7 * u * u)));
    }
    lower.insert(lower.end(), lower_edge.begin(), lower_edge.end());
    cv::fillPoly(face, std::vector<std::vector<cv::Point>>{lower}, s.background_bgr, cv::LINE_AA, kShift);
    cv::polylines(face, std::vector<std::vector<cv::Point>>{lower_edge}, false, s.background_bgr * 0.5,
                  std::max(2, width_px_ / 40), cv::LINE_AA, kShift);
  }
  return face;
}

cv::Mat EyeRenderer::render_pair(const EyesPose& pose) const {
  cv::Mat pair;
  cv::hconcat(render(Side::Right, pose), render(Side::Left, pose), pair);
  return pair;
}

}  // namespace conbe::eyes
