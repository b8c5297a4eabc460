#include "som_pictures.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace conbe::cognition {

namespace {

const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kWhite(255, 255, 255);

cv::Scalar palette(int i) {
  // 10 distinguishable colours (BGR).
  static constexpr int kColors[10][3] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},  {40, 39, 214},  {189, 103, 148},
                                         {75, 86, 140},  {194, 119, 227}, {127, 127, 127}, {34, 189, 188}, {207, 190, 23}};
  const auto& c = kColors[static_cast<std::size_t>(i) % 10];
  return cv::Scalar(c[0], c[1], c[2]);
}

/// Centre of a node's cell, in pixels from the map's origin.
cv::Point2d centre(const som::Grid& g, std::size_t node, int cell_px) {
  const som::Position p = g.position(node);
  return {(p.x + 0.5) * cell_px, (p.y + 0.5) * cell_px};
}

cv::Size map_size(const som::Grid& g, int cell_px) {
  if (g.topology() == som::Topology::Hexagonal) {
    return {static_cast<int>((static_cast<double>(g.cols()) + 0.5) * cell_px + 1),
            static_cast<int>((static_cast<double>(g.rows() - 1) * som::kHexRowPitch + 1.0) * cell_px + 1)};
  }
  return {static_cast<int>(g.cols()) * cell_px + 1, static_cast<int>(g.rows()) * cell_px + 1};
}

void fill_cell(cv::Mat& img, const som::Grid& g, std::size_t node, int cell_px, cv::Point origin, const cv::Scalar& color,
               int thickness = -1) {
  const cv::Point2d c = centre(g, node, cell_px) + cv::Point2d(origin);
  if (g.topology() == som::Topology::Hexagonal) {
    std::vector<cv::Point> hex;
    const double r = cell_px / std::sqrt(3.0);  // pointy-top hexagon of width cell_px
    for (int k = 0; k < 6; ++k) {
      const double a = CV_PI / 180.0 * (60.0 * k - 90.0);
      hex.emplace_back(static_cast<int>(std::lround(c.x + r * std::cos(a))), static_cast<int>(std::lround(c.y + r * std::sin(a))));
    }
    if (thickness < 0) {
      cv::fillConvexPoly(img, hex, color, cv::LINE_AA);
    } else {
      cv::polylines(img, hex, true, color, thickness, cv::LINE_AA);
    }
    return;
  }
  const int half = cell_px / 2;
  const cv::Point tl(static_cast<int>(c.x) - half, static_cast<int>(c.y) - half);
  cv::rectangle(img, cv::Rect(tl, cv::Size(cell_px, cell_px)), color, thickness);
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45, const cv::Scalar& color = kBlack) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

cv::Scalar heat(double v01) {
  cv::Mat one(1, 1, CV_8UC1, cv::Scalar(std::clamp(v01, 0.0, 1.0) * 255.0));
  cv::Mat out;
  cv::applyColorMap(one, out, cv::COLORMAP_VIRIDIS);
  const auto p = out.at<cv::Vec3b>(0, 0);
  return cv::Scalar(p[0], p[1], p[2]);
}

std::string fmt(double v, const char* f = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

cv::Mat draw_labelled_map(const som::SavedMap& map, const Eigen::MatrixXd& patterns, const std::string& title) {
  const som::Grid& g = map.som.grid();
  const int cell = std::max(8, 600 / static_cast<int>(std::max(g.rows(), g.cols())));
  const cv::Size ms = map_size(g, cell);
  const int legend_w = 200;
  cv::Mat img(ms.height + 60, ms.width + legend_w + 30, CV_8UC3, kWhite);
  const cv::Point origin(10, 40);
  text(img, title, {10, 25}, 0.6);
  for (std::size_t j = 0; j < g.size(); ++j) {
    const cv::Scalar base = map.labels.empty() ? cv::Scalar(220, 220, 220) : palette(map.labels[j]);
    fill_cell(img, g, j, cell, origin, base * 0.45 + cv::Scalar(140, 140, 140));  // pale class colour
  }
  for (Eigen::Index p = 0; p < patterns.rows(); ++p) {
    const std::size_t b = map.som.bmu(patterns.row(p).transpose());
    fill_cell(img, g, b, cell, origin, palette(static_cast<int>(p)));
    fill_cell(img, g, b, cell, origin, cv::Scalar(160, 30, 0), 2);  // the thesis's blue winner cells
    const cv::Point2d c = centre(g, b, cell) + cv::Point2d(origin);
    text(img, std::to_string(p + 1), {static_cast<int>(c.x) - 4, static_cast<int>(c.y) + 4}, 0.4, kWhite);
  }
  const int lx = origin.x + ms.width + 15;
  for (std::size_t k = 0; k < map.class_names.size(); ++k) {
    const int y = origin.y + 10 + static_cast<int>(k) * 22;
    cv::rectangle(img, cv::Rect(lx, y - 10, 14, 14), palette(static_cast<int>(k)), -1);
    text(img, std::to_string(k + 1) + " " + map.class_names[k], {lx + 20, y + 2});
  }
  return img;
}

cv::Mat draw_node_values(const som::Grid& g, const Eigen::VectorXd& values, const std::string& title, int cell_px) {
  const cv::Size ms = map_size(g, cell_px);
  cv::Mat img(ms.height + 60, std::max(ms.width + 20, 260), CV_8UC3, kWhite);
  const cv::Point origin(10, 40);
  const double lo = values.minCoeff();
  const double hi = values.maxCoeff();
  text(img, title, {10, 18}, 0.5);
  text(img, "min " + fmt(lo) + "  max " + fmt(hi), {10, 34}, 0.4);
  for (std::size_t j = 0; j < g.size(); ++j) {
    const double v = hi > lo ? (values[static_cast<Eigen::Index>(j)] - lo) / (hi - lo) : 0.5;
    fill_cell(img, g, j, cell_px, origin, heat(v));
  }
  return img;
}

cv::Mat draw_component_planes(const som::SavedMap& map, const std::string& title) {
  const som::Grid& g = map.som.grid();
  const int cell = std::max(4, 240 / static_cast<int>(std::max(g.rows(), g.cols())));
  std::vector<cv::Mat> planes;
  for (std::size_t k = 0; k < map.som.dim(); ++k) {
    const std::string name = k < map.feature_names.size() ? map.feature_names[k] : "input " + std::to_string(k);
    planes.push_back(draw_node_values(g, map.som.weights().col(static_cast<Eigen::Index>(k)), name, cell));
  }
  int w = 0, h = 0;
  for (const auto& p : planes) {
    w += p.cols;
    h = std::max(h, p.rows);
  }
  cv::Mat img(h + 30, w, CV_8UC3, kWhite);
  text(img, title, {10, 20}, 0.6);
  int x = 0;
  for (const auto& p : planes) {
    p.copyTo(img(cv::Rect(x, 30, p.cols, p.rows)));
    x += p.cols;
  }
  return img;
}

cv::Mat draw_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
                   const std::vector<Series>& series) {
  const int w = 720, h = 480, left = 80, right = 20, top = 60, bottom = 60;
  cv::Mat img(h, w, CV_8UC3, kWhite);
  double x0 = 1e300, x1 = -1e300, y0 = 0.0, y1 = -1e300;
  for (const auto& s : series) {
    for (double v : s.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
    for (double v : s.y) y1 = std::max(y1, v);
  }
  if (!(x1 > x0)) x1 = x0 + 1;
  if (!(y1 > y0)) y1 = y0 + 1;
  y1 *= 1.05;
  auto px = [&](double x, double y) {
    return cv::Point(left + static_cast<int>((x - x0) / (x1 - x0) * (w - left - right)),
                     h - bottom - static_cast<int>((y - y0) / (y1 - y0) * (h - top - bottom)));
  };
  text(img, title, {left, 25}, 0.6);
  cv::line(img, px(x0, y0), px(x1, y0), kBlack, 1);
  cv::line(img, px(x0, y0), px(x0, y1), kBlack, 1);
  for (int i = 0; i <= 5; ++i) {
    const double xv = x0 + (x1 - x0) * i / 5.0;
    const double yv = y0 + (y1 - y0) * i / 5.0;
    cv::line(img, px(xv, y0), px(xv, y0) + cv::Point(0, 5), kBlack, 1);
    text(img, fmt(xv, "%.4g"), px(xv, y0) + cv::Point(-12, 20), 0.4);
    cv::line(img, px(x0, yv), px(x0, yv) - cv::Point(5, 0), kBlack, 1);
    cv::line(img, px(x0, yv), px(x1, yv), cv::Scalar(230, 230, 230), 1);
    text(img, fmt(yv, "%.3g"), px(x0, yv) + cv::Point(-60, 4), 0.4);
  }
  text(img, x_label, {w / 2 - 40, h - 15}, 0.5);
  text(img, y_label, {5, top - 12}, 0.45);
  int legend_y = top + 15;
  for (const auto& s : series) {
    for (std::size_t i = 1; i < s.x.size(); ++i) cv::line(img, px(s.x[i - 1], s.y[i - 1]), px(s.x[i], s.y[i]), s.color, 2, cv::LINE_AA);
    if (s.x.size() < 20)
      for (std::size_t i = 0; i < s.x.size(); ++i) cv::circle(img, px(s.x[i], s.y[i]), 3, s.color, -1, cv::LINE_AA);
    cv::line(img, {w - 200, legend_y - 4}, {w - 175, legend_y - 4}, s.color, 2);
    text(img, s.name, {w - 170, legend_y}, 0.45);
    legend_y += 20;
  }
  return img;
}

cv::Mat draw_bars(const std::string& title, const std::vector<std::string>& names, const std::vector<double>& values) {
  const int bar = 70, h = 360, top = 40, bottom = 60;
  const int w = 60 + bar * static_cast<int>(names.size());
  cv::Mat img(h, w, CV_8UC3, kWhite);
  text(img, title, {10, 25}, 0.55);
  const int base = h - bottom;
  cv::line(img, {40, base}, {w - 10, base}, kBlack, 1);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double v = std::clamp(values[i], 0.0, 1.0);
    const int x = 50 + static_cast<int>(i) * bar;
    const int top_y = base - static_cast<int>(v * (h - top - bottom));
    cv::rectangle(img, cv::Rect(x, top_y, bar - 16, base - top_y), palette(static_cast<int>(i)), -1);
    text(img, fmt(values[i], "%.2f"), {x, top_y - 5}, 0.4);
    text(img, names[i].substr(0, 9), {x - 4, base + 18}, 0.38);
  }
  return img;
}

void write_png(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write picture '" + path + "'");
}

}  // namespace conbe::cognition
