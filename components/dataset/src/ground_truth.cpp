#include "conbe/dataset/ground_truth.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace conbe::dataset {
namespace {

constexpr const char* kClassNames[4] = {"red", "flesh", "green", "blue"};

std::string header() {
  std::ostringstream h;
  h << "camera,seq,stamp_ns,phase,green_distance_cm,blue_distance_cm";
  for (const char* c : kClassNames) h << "," << c << "_ratio," << c << "_area_px," << c << "_cx_px," << c << "_cy_px";
  return h.str();
}

}  // namespace

void write_truth_csv(const std::vector<TruthRow>& rows, const std::string& path) {
  std::ofstream out(path);
  out << header() << "\n" << std::setprecision(10);
  for (const auto& r : rows) {
    out << r.camera << "," << r.seq << "," << r.stamp_ns << "," << r.phase << "," << r.green_distance_cm << ","
        << r.blue_distance_cm;
    for (const auto& c : r.classes) out << "," << c.ratio << "," << c.area_px << "," << c.centroid_x_px << "," << c.centroid_y_px;
    out << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<TruthRow> read_truth_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open ground truth");
  std::string line;
  if (!std::getline(in, line) || line != header()) throw std::runtime_error(path + ":1: unexpected ground-truth header");
  std::vector<TruthRow> rows;
  int line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    if (f.size() != 6 + 4 * 4) throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected 22 columns");
    try {
      TruthRow r;
      r.camera = f[0];
      r.seq = std::stoull(f[1]);
      r.stamp_ns = std::stoll(f[2]);
      r.phase = f[3];
      r.green_distance_cm = std::stod(f[4]);
      r.blue_distance_cm = std::stod(f[5]);
      for (std::size_t c = 0; c < 4; ++c) {
        r.classes[c].ratio = std::stod(f[6 + 4 * c]);
        r.classes[c].area_px = std::stod(f[7 + 4 * c]);
        r.classes[c].centroid_x_px = std::stod(f[8 + 4 * c]);
        r.classes[c].centroid_y_px = std::stod(f[9 + 4 * c]);
      }
      rows.push_back(r);
    } catch (const std::logic_error&) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a number");
    }
  }
  return rows;
}

}  // namespace conbe::dataset
