// Saving and loading a SOM: versioned text, bit-exact round trip, malformed files refused.
#include "conbe/som/map_file.hpp"
#include "conbe/som/training.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

namespace conbe::som {
namespace {

SavedMap trained(Topology topo) {
  Som som(Grid(6, 7, topo), 3);
  Eigen::MatrixXd data(4, 3);
  data << 0.1, 0.2, 0.3, 0.9, 0.1, 0.5, 0.3, 0.3, 0.9, 0.0, 1.0, 0.0;
  TrainingOptions opt;
  opt.schedule.epochs = 10;
  opt.schedule.sigma0 = 3;
  train(som, data, opt);
  SavedMap map{som, {"a", "b", "c"}, {"one", "two"}, std::vector<int>(42, 0)};
  map.labels[5] = 1;
  return map;
}

TEST(SomMapFile, RoundTripIsBitExact) {
  for (Topology topo : {Topology::Rectangular, Topology::Hexagonal}) {
    SavedMap map = trained(topo);
    // Values whose decimal form would not round-trip at %.15g.
    Eigen::MatrixXd w = map.som.weights();
    w(0, 0) = 0.1 + 0.2;
    w(1, 1) = std::nextafter(1.0, 0.0);
    w(2, 2) = std::numeric_limits<double>::denorm_min();
    w(3, 0) = -0.0;
    map.som.set_weights(w);
    const std::string path = ::testing::TempDir() + "/map_" + to_string(topo) + ".som";
    save_map(path, map);
    const SavedMap back = load_map(path);
    EXPECT_EQ(back.som.grid(), map.som.grid());
    ASSERT_EQ(back.som.weights().rows(), w.rows());
    for (Eigen::Index j = 0; j < w.rows(); ++j)
      for (Eigen::Index k = 0; k < w.cols(); ++k) {
        const double a = w(j, k), b = back.som.weights()(j, k);
        EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << j << "," << k;
      }
    EXPECT_EQ(back.feature_names, map.feature_names);
    EXPECT_EQ(back.class_names, map.class_names);
    EXPECT_EQ(back.labels, map.labels);
    EXPECT_EQ(map_to_text(back), map_to_text(map));
    std::remove(path.c_str());
  }
}

TEST(SomMapFile, OptionalPartsMayBeAbsent) {
  SavedMap map{Som(Grid(2, 2), 2), {}, {}, {}};
  const SavedMap back = map_from_text(map_to_text(map), "mem");
  EXPECT_TRUE(back.labels.empty());
  EXPECT_TRUE(back.class_names.empty());
  EXPECT_TRUE(back.feature_names.empty());
}

std::string error_of(const std::string& text) {
  try {
    (void)map_from_text(text, "m.som");
  } catch (const MapFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SomMapFile, MalformedFilesNameTheLine) {
  const std::string good = map_to_text(SavedMap{Som(Grid(1, 2), 2), {"x", "y"}, {"c"}, {0, 0}});
  EXPECT_EQ(error_of(good), "no error");
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(error_of(replaced("conbe-som 1", "conbe-som 2")),
            "m.som:1: SOM map file version 2 is not supported (this build reads version 1)");
  EXPECT_EQ(error_of("hello\n"), "m.som:1: not a conbe SOM map file (expected 'conbe-som 1')");
  EXPECT_EQ(error_of(replaced("rectangular", "round")),
            "m.som:2: unknown SOM topology 'round' (expected rectangular or hexagonal)");
  EXPECT_EQ(error_of(replaced("rows 1", "rows x")), "m.som:3: expected an integer in [1, 1000000], got 'x'");
  EXPECT_EQ(error_of(replaced("labels 0 0", "labels 0 3")), "m.som:8: expected an integer in [0, 0], got '3'");
  EXPECT_EQ(error_of(replaced("labels 0 0", "labels 0")), "m.som:8: expected 2 labels, got 1");
  std::string nan_weight = good;
  const auto at = nan_weight.find("weights\n") + 8;
  nan_weight.replace(at, nan_weight.find(' ', at) - at, "nan");
  EXPECT_EQ(error_of(nan_weight), "m.som:10: weight 'nan' is not finite");
  EXPECT_EQ(error_of(good.substr(0, good.size() - 4)), "m.som:12: unexpected end of file, expected 'end'");
  EXPECT_NE(error_of(replaced("features x y", "features x")).find("m.som:6: expected 2 feature names"),
            std::string::npos);
  EXPECT_THROW(load_map("/nonexistent/dir/x.som"), MapFileError);
}

}  // namespace
}  // namespace conbe::som
