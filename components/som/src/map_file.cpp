#include "conbe/som/map_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace conbe::som {

namespace {

std::string hex(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

void check_names(const std::vector<std::string>& names, const char* what) {
  for (const auto& n : names) {
    if (n.empty() || n == "-" || n.find_first_of(" \t\r\n") != std::string::npos) {
      throw MapFileError(std::string("SOM map file: ") + what + " name '" + n + "' must be one word");
    }
  }
}

void write_list(std::ostream& out, const char* key, const std::vector<std::string>& items) {
  out << key;
  if (items.empty()) out << " -";
  for (const auto& s : items) out << ' ' << s;
  out << '\n';
}

class Reader {
 public:
  Reader(const std::string& text, std::string origin) : in_(text), origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw MapFileError(origin_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  /// Next line split into words; fails at the end of the text.
  std::vector<std::string> next(const char* expecting) {
    std::string line;
    if (!std::getline(in_, line)) {
      ++line_no_;
      fail(std::string("unexpected end of file, expected ") + expecting);
    }
    ++line_no_;
    std::istringstream words(line);
    std::vector<std::string> out;
    for (std::string w; words >> w;) out.push_back(w);
    return out;
  }
  std::vector<std::string> keyed(const std::string& key) {
    auto words = next(("'" + key + "'").c_str());
    if (words.empty() || words[0] != key) fail("expected '" + key + "'");
    words.erase(words.begin());
    return words;
  }
  std::size_t count(const std::string& key) {
    const auto words = keyed(key);
    if (words.size() != 1) fail("expected '" + key + " N'");
    return static_cast<std::size_t>(integer(words[0], 1, 1'000'000));
  }
  long integer(const std::string& word, long min, long max) const {
    errno = 0;
    char* end = nullptr;
    const long v = std::strtol(word.c_str(), &end, 10);
    if (errno != 0 || end == word.c_str() || *end != '\0' || v < min || v > max) {
      fail("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got '" + word + "'");
    }
    return v;
  }
  double number(const std::string& word) const {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (errno != 0 || end == word.c_str() || *end != '\0') fail("expected a number, got '" + word + "'");
    if (!std::isfinite(v)) fail("weight '" + word + "' is not finite");
    return v;
  }

 private:
  std::istringstream in_;
  std::string origin_;
  int line_no_ = 0;
};

std::vector<std::string> optional_list(std::vector<std::string> words) {
  if (words.size() == 1 && words[0] == "-") return {};
  return words;
}

}  // namespace

std::string map_to_text(const SavedMap& map) {
  const Som& som = map.som;
  if (!map.feature_names.empty() && map.feature_names.size() != som.dim())
    throw MapFileError("SOM map file: feature names do not match the input dimension");
  if (!map.labels.empty() && map.labels.size() != som.size())
    throw MapFileError("SOM map file: labels do not match the number of nodes");
  check_names(map.feature_names, "feature");
  check_names(map.class_names, "class");
  std::ostringstream out;
  out << "conbe-som " << kMapFileVersion << '\n';
  out << "topology " << to_string(som.grid().topology()) << '\n';
  out << "rows " << som.grid().rows() << '\n' << "cols " << som.grid().cols() << '\n' << "dim " << som.dim() << '\n';
  write_list(out, "features", map.feature_names);
  write_list(out, "classes", map.class_names);
  out << "labels";
  if (map.labels.empty()) out << " -";
  for (const int l : map.labels) out << ' ' << l;
  out << "\nweights\n";
  const Eigen::MatrixXd& w = som.weights();
  for (Eigen::Index j = 0; j < w.rows(); ++j) {
    for (Eigen::Index k = 0; k < w.cols(); ++k) out << (k ? " " : "") << hex(w(j, k));
    out << '\n';
  }
  out << "end\n";
  return out.str();
}

SavedMap map_from_text(const std::string& text, const std::string& origin) {
  Reader in(text, origin);
  {
    const auto magic = in.next("'conbe-som 1'");
    if (magic.size() != 2 || magic[0] != "conbe-som") in.fail("not a conbe SOM map file (expected 'conbe-som 1')");
    const long version = in.integer(magic[1], 0, 1'000'000);
    if (version != kMapFileVersion) {
      in.fail("SOM map file version " + magic[1] + " is not supported (this build reads version " +
              std::to_string(kMapFileVersion) + ")");
    }
  }
  const auto topo = in.keyed("topology");
  if (topo.size() != 1) in.fail("expected 'topology rectangular|hexagonal'");
  Topology topology = Topology::Rectangular;
  try {
    topology = topology_from_string(topo[0]);
  } catch (const std::invalid_argument& e) {
    in.fail(e.what());
  }
  const std::size_t rows = in.count("rows");
  const std::size_t cols = in.count("cols");
  const std::size_t dim = in.count("dim");
  if (rows * cols > 10'000'000) in.fail("map too large");
  SavedMap map{Som(Grid(rows, cols, topology), dim), {}, {}, {}};
  map.feature_names = optional_list(in.keyed("features"));
  if (!map.feature_names.empty() && map.feature_names.size() != dim)
    in.fail("expected " + std::to_string(dim) + " feature names, got " + std::to_string(map.feature_names.size()));
  map.class_names = optional_list(in.keyed("classes"));
  const auto labels = optional_list(in.keyed("labels"));
  if (!labels.empty()) {
    if (labels.size() != rows * cols)
      in.fail("expected " + std::to_string(rows * cols) + " labels, got " + std::to_string(labels.size()));
    const long max_label = map.class_names.empty() ? 1'000'000 : static_cast<long>(map.class_names.size()) - 1;
    for (const auto& l : labels) map.labels.push_back(static_cast<int>(in.integer(l, 0, max_label)));
  }
  if (in.keyed("weights").size() != 0) in.fail("expected 'weights'");
  Eigen::MatrixXd w(static_cast<Eigen::Index>(rows * cols), static_cast<Eigen::Index>(dim));
  for (Eigen::Index j = 0; j < w.rows(); ++j) {
    const auto words = in.next("a line of weights");
    if (words.size() != dim)
      in.fail("expected " + std::to_string(dim) + " weights for node " + std::to_string(j) + ", got " +
              std::to_string(words.size()));
    for (Eigen::Index k = 0; k < w.cols(); ++k) w(j, k) = in.number(words[static_cast<std::size_t>(k)]);
  }
  if (in.keyed("end").size() != 0) in.fail("expected 'end'");
  map.som.set_weights(w);
  return map;
}

void save_map(const std::string& path, const SavedMap& map) {
  const std::string text = map_to_text(map);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw MapFileError("cannot write SOM map file '" + path + "'");
  out << text;
  out.flush();
  if (!out) throw MapFileError("error writing SOM map file '" + path + "'");
}

SavedMap load_map(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapFileError("cannot open SOM map file '" + path + "'");
  std::ostringstream buf;
  buf << in.rdbuf();
  return map_from_text(buf.str(), path);
}

}  // namespace conbe::som
