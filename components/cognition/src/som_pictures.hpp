#pragma once
// PNG pictures of trained maps for conbe-som (OpenCV): the labelled maps (Figs. 4-26 .. 4-28), node
// values (U-matrix, component planes, similarities) and line charts (Figs. 4-29, 4-30).

#include "conbe/som/map_file.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace conbe::cognition {

/// Every node coloured by its label; the BMU of each pattern outlined and named (the thesis's blue
/// cells); a legend of the classes.
[[nodiscard]] cv::Mat draw_labelled_map(const som::SavedMap& map, const Eigen::MatrixXd& patterns, const std::string& title);

/// One value per node as a heat map (viridis), with its range in the title line.
[[nodiscard]] cv::Mat draw_node_values(const som::Grid& grid, const Eigen::VectorXd& values, const std::string& title,
                                       int cell_px = 16);

/// The component planes: one heat map per input dimension, side by side.
[[nodiscard]] cv::Mat draw_component_planes(const som::SavedMap& map, const std::string& title);

struct Series {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
  cv::Scalar color;
};
/// A line chart with axes, ticks and a legend.
[[nodiscard]] cv::Mat draw_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
                                 const std::vector<Series>& series);

/// A bar chart (Fig. 4-31: factor values per class).
[[nodiscard]] cv::Mat draw_bars(const std::string& title, const std::vector<std::string>& names,
                                const std::vector<double>& values);

/// Writes `image` as PNG; throws std::runtime_error when it cannot.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace conbe::cognition
