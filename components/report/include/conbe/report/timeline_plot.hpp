#pragma once
// The timeline as a picture in the manner of the thesis's Figs. 4-37 and 4-42: against time, a
// panel of motivation and total dopamine, a panel of the emotional states (six rows, the intensity
// of each emotion's probability as shading, the expressed emotion as a line through its row), and
// a panel of the behavioral states (nine rows, likewise). Phases of the ground truth, when known,
// are marked along the top.

#include "conbe/report/timeline.hpp"

#include <opencv2/core/mat.hpp>

#include <string>
#include <vector>

namespace conbe::report {

struct PlotOptions {
  int width_px = 1400;
  std::string title;
};

/// Draws the rows (in time order) into a BGR image. An empty timeline gives the axes only.
[[nodiscard]] cv::Mat draw_timeline(const std::vector<TimelineRow>& rows, const PlotOptions& options);

}  // namespace conbe::report
