#pragma once
// Draws the two eyes of Conbe-I (§3.1.2: two LCDs in the head; the thesis used an OpenGL simulator):
// sclera, iris and pupil moved by the gaze, and lids shaped by the emotion. Pure: no windows, no I/O.

#include "conbe/eyes/eye_style.hpp"
#include "conbe/eyes/gaze.hpp"

#include <opencv2/core.hpp>

namespace conbe::eyes {

enum class Side { Left, Right };  // the robot's left and right eye

struct EyesPose {
  Emotion emotion = Emotion::Neutral;
  Gaze gaze;
  double blink = 0.0;  // 0 open .. 1 closed
};

class EyeRenderer {
 public:
  /// One eye is width_px x height_px (> 0).
  EyeRenderer(int width_px, int height_px);

  /// One eye, CV_8UC3 (BGR).
  [[nodiscard]] cv::Mat render(Side side, const EyesPose& pose) const;
  /// Both eyes side by side as the robot's face shows them to a viewer: its right eye on the left.
  [[nodiscard]] cv::Mat render_pair(const EyesPose& pose) const;

  [[nodiscard]] int width_px() const { return width_px_; }
  [[nodiscard]] int height_px() const { return height_px_; }

 private:
  int width_px_;
  int height_px_;
};

}  // namespace conbe::eyes
