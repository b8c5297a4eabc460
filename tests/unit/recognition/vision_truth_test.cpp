// The vision library against the generator's ground truth: pixel ratios within 2 % (absolute, of
// the image), centroids within 1 px at 80x60, feeling distances for frames rendered at known
// distances.

#include "conbe/dataset/scene_renderer.hpp"
#include "conbe/vision/feature_extractor.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using conbe::dataset::ScenarioOptions;
using conbe::vision::ColorClass;

struct Variant {
  const char* name;
  int condition;
  double noise, lighting;
  bool distractors;
};

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class AgainstTruth : public ::testing::TestWithParam<Variant> {};

TEST_P(AgainstTruth, RatiosCentroidsAndDistances) {
  const Variant v = GetParam();
  ScenarioOptions o;
  o.condition = v.condition;
  o.noise_sigma = v.noise;
  o.lighting_amplitude = v.lighting;
  o.distractors = v.distractors;
  o.duration_s = 20.0;
  int centroids = 0, distances = 0;
  double worst_ratio = 0, worst_centroid = 0, worst_distance = 0;
  for (const char* camera : {"head", "hand"}) {
    conbe::vision::FeatureExtractor fx;
    for (uint64_t seq = 0; seq < 600; seq += 7) {
      const auto frame = conbe::dataset::render_frame(o, camera, seq);
      const auto truth = conbe::dataset::truth_of(frame, camera, seq, 0, 80);
      const auto f = fx.process(frame.bgr);
      for (ColorClass c : conbe::vision::kAllColorClasses) {
        const auto& t = truth.classes[conbe::vision::index(c)];
        const auto& m = f.of(c);
        worst_ratio = std::max(worst_ratio, std::fabs(m.ratio - t.ratio));
        EXPECT_NEAR(m.ratio, t.ratio, 0.02) << camera << " seq " << seq << " " << name(c);
        if (t.area_px >= 20.0) {
          ASSERT_TRUE(m.present) << camera << " seq " << seq << " " << name(c);
          EXPECT_EQ(m.blobs.size(), 1u) << camera << " seq " << seq << " " << name(c);
          const double err = std::hypot(m.blobs[0].centroid_x_px - t.centroid_x_px, m.blobs[0].centroid_y_px - t.centroid_y_px);
          worst_centroid = std::max(worst_centroid, err);
          EXPECT_LT(err, 1.0) << camera << " seq " << seq << " " << name(c);
          ++centroids;
        }
      }
      // Hand camera: the object is rendered with the (4-8, 4-9) pixel count of its distance.
      const double truth_cm = v.condition == 1 ? frame.green_distance_cm : frame.blue_distance_cm;
      if (std::string(camera) == "hand" && truth_cm > 0) {
        const auto& m = f.of(v.condition == 1 ? ColorClass::Green : ColorClass::Blue);
        ASSERT_TRUE(m.present);
        const double err = std::fabs(m.feeling_distance_cm - truth_cm);
        worst_distance = std::max(worst_distance, err);
        EXPECT_LT(err, std::max(1.0, 0.03 * truth_cm)) << "seq " << seq << " truth " << truth_cm;
        ++distances;
      }
    }
  }
  EXPECT_GT(centroids, 50);
  EXPECT_GT(distances, 30);
  std::cout << v.name << ": worst ratio error " << worst_ratio << ", centroid " << worst_centroid << " px, distance "
            << worst_distance << " cm\n";
}

INSTANTIATE_TEST_SUITE_P(Scenarios, AgainstTruth,
                         ::testing::Values(Variant{"condition1", 1, 2.0, 0.0, false}, Variant{"condition2", 2, 2.0, 0.0, false},
                                           Variant{"condition1_hard", 1, 4.0, 0.25, true},
                                           Variant{"condition2_hard", 2, 4.0, 0.25, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
