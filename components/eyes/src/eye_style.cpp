#include "conbe/eyes/eye_style.hpp"

namespace conbe::eyes {

EyeStyle style_for(Emotion emotion) {
  EyeStyle s;
  s.sclera_bgr = cv::Scalar(245, 245, 245);
  switch (emotion) {
    case Emotion::Neutral:  // calm: grey-blue iris, relaxed lids
      s.background_bgr = cv::Scalar(45, 45, 45);
      s.iris_bgr = cv::Scalar(160, 120, 70);
      s.upper_lid = 0.20;
      break;
    case Emotion::Hope:  // bright green, wide and looking up, inner corners lifted
      s.background_bgr = cv::Scalar(70, 60, 25);
      s.iris_bgr = cv::Scalar(70, 200, 60);
      s.upper_lid = 0.05;
      s.upper_slant = 0.15;
      s.pupil_ratio = 0.50;
      s.gaze_bias_y = -0.30;
      break;
    case Emotion::Happiness:  // warm amber, big pupils, the lower lid smiling
      s.background_bgr = cv::Scalar(40, 90, 150);
      s.iris_bgr = cv::Scalar(0, 165, 255);
      s.upper_lid = 0.10;
      s.lower_lid = 0.45;
      s.pupil_ratio = 0.55;
      break;
    case Emotion::Sadness:  // deep blue, heavy lids drooping to the outer corners, looking down
      s.background_bgr = cv::Scalar(90, 40, 20);
      s.iris_bgr = cv::Scalar(200, 90, 30);
      s.upper_lid = 0.45;
      s.upper_slant = 0.35;
      s.pupil_ratio = 0.40;
      s.gaze_bias_y = 0.45;
      break;
    case Emotion::Fear:  // wide open, small iris and tiny pupils, pale violet
      s.background_bgr = cv::Scalar(60, 20, 60);
      s.iris_bgr = cv::Scalar(210, 150, 200);
      s.iris_radius = 0.17;
      s.pupil_ratio = 0.22;
      s.eye_height = 0.95;
      s.upper_lid = 0.0;
      break;
    case Emotion::Disgust:  // narrowed, lids pressed together, inner corners down, olive iris
      s.background_bgr = cv::Scalar(20, 70, 45);
      s.iris_bgr = cv::Scalar(30, 140, 120);
      s.upper_lid = 0.45;
      s.upper_slant = -0.30;
      s.lower_lid = 0.30;
      s.pupil_ratio = 0.35;
      break;
  }
  return s;
}

}  // namespace conbe::eyes
