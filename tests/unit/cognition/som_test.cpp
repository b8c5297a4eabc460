// The SOM library against §2.1 and Table 4.4: decay schedules, lattice, BMU, training, quality.
#include "conbe/som/grid.hpp"
#include "conbe/som/labels.hpp"
#include "conbe/som/quality.hpp"
#include "conbe/som/random.hpp"
#include "conbe/som/schedule.hpp"
#include "conbe/som/som.hpp"
#include "conbe/som/training.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

namespace conbe::som {
namespace {

TEST(SomSchedule, DefaultsAreTable44) {
  const Schedule s;
  EXPECT_EQ(s.epochs, 200.0);
  EXPECT_EQ(s.eta0, 0.08);
  EXPECT_EQ(s.sigma0, 15.0);
  EXPECT_EQ(s.tau_epochs, 200.0);  // our choice: tau = T
}

TEST(SomSchedule, RadiusDecayFollows213And214) {
  const Schedule s;
  const double lambda = 200.0 / std::log(15.0);  // eq. 2-14
  EXPECT_DOUBLE_EQ(s.lambda_epochs(), lambda);
  for (double t : {0.0, 0.5, 1.0, 10.0, 77.7, 150.0, 200.0}) {
    EXPECT_NEAR(s.sigma(t), 15.0 * std::exp(-t / lambda), 1e-12) << t;  // eq. 2-13
  }
  EXPECT_DOUBLE_EQ(s.sigma(0.0), 15.0);
  EXPECT_NEAR(s.sigma(200.0), 1.0, 1e-12);  // sigma reaches 1 at t = T
}

TEST(SomSchedule, LearningRateDecayFollows219) {
  Schedule s;
  s.tau_epochs = 50.0;
  for (double t : {0.0, 1.0, 25.0, 50.0, 199.0}) EXPECT_NEAR(s.eta(t), 0.08 * std::exp(-t / 50.0), 1e-15) << t;
  EXPECT_NEAR(Schedule{}.eta(200.0), 0.08 / std::exp(1.0), 1e-15);  // tau = T: eta0 / e at the end
}

TEST(SomSchedule, RejectsInvalidValues) {
  Schedule s;
  s.sigma0 = 1.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.eta0 = 0.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = {};
  s.tau_epochs = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

TEST(SomRandom, SequenceIsFixedBySeed) {
  Random a(42);
  Random b(42);
  for (int i = 0; i < 100; ++i) {
    const double u = a.uniform01();
    EXPECT_EQ(u, b.uniform01());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // mt19937_64's output is fixed by the standard: the 10000th value for the default seed.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
  // Our uniform01 is the top 53 bits of one output.
  Random c(5489);
  std::mt19937_64 ref(5489);
  EXPECT_EQ(c.uniform01(), static_cast<double>(ref() >> 11) / 9007199254740992.0);
}

TEST(SomRandom, IndexAndShuffleCoverTheRange) {
  Random r(7);
  std::set<std::size_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(r.index(9));
  EXPECT_EQ(seen.size(), 9u);
  EXPECT_EQ(*seen.rbegin(), 8u);
  std::vector<int> v{0, 1, 2, 3, 4, 5, 6, 7, 8};
  r.shuffle(v);
  EXPECT_EQ(std::set<int>(v.begin(), v.end()).size(), 9u);
  double sum = 0, sum_sq = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.03);
  EXPECT_NEAR(sum_sq / n, 1.0, 0.05);
}

TEST(SomGrid, RectangularPositionsAndAdjacency) {
  const Grid g(3, 4, Topology::Rectangular);
  EXPECT_EQ(g.size(), 12u);
  EXPECT_EQ(g.index(1, 2), 6u);
  EXPECT_DOUBLE_EQ(g.position(6).x, 2.0);
  EXPECT_DOUBLE_EQ(g.position(6).y, 1.0);
  EXPECT_DOUBLE_EQ(g.lateral_distance_sq(g.index(0, 0), g.index(2, 3)), 13.0);
  // Lattice: 4-neighbourhood; Moore: 8-neighbourhood.
  EXPECT_EQ(g.neighbours(g.index(1, 1)).size(), 4u);
  EXPECT_EQ(g.neighbours(g.index(1, 1), Adjacency::Moore).size(), 8u);
  EXPECT_EQ(g.neighbours(g.index(0, 0)).size(), 2u);
  EXPECT_FALSE(g.adjacent(g.index(0, 0), g.index(1, 1)));
  EXPECT_TRUE(g.adjacent(g.index(0, 0), g.index(1, 1), Adjacency::Moore));
  EXPECT_FALSE(g.adjacent(g.index(0, 3), g.index(1, 0), Adjacency::Moore));  // no wrap-around
  EXPECT_FALSE(g.adjacent(5, 5));
}

TEST(SomGrid, HexagonalNeighboursAreAtDistanceOne) {
  const Grid g(5, 5, Topology::Hexagonal);
  for (std::size_t node : {g.index(2, 2), g.index(1, 2), g.index(3, 1)}) {
    const auto n = g.neighbours(node);
    EXPECT_EQ(n.size(), 6u) << node;
    for (std::size_t m : n) EXPECT_NEAR(g.lateral_distance_sq(node, m), 1.0, 1e-12);
  }
  // Odd rows are shifted right by half a node.
  EXPECT_DOUBLE_EQ(g.position(g.index(1, 0)).x, 0.5);
  EXPECT_NEAR(g.position(g.index(1, 0)).y, std::sqrt(3.0) / 2.0, 1e-15);
  EXPECT_TRUE(g.adjacent(g.index(1, 2), g.index(0, 3)));   // odd row: up-right
  EXPECT_FALSE(g.adjacent(g.index(1, 2), g.index(0, 1)));  // odd row: not up-left-left
  EXPECT_TRUE(g.adjacent(g.index(2, 2), g.index(1, 1)));   // even row: up-left
  EXPECT_THROW(Grid(0, 3), std::invalid_argument);
}

TEST(SomMap, BmuIsArgminOfEuclideanDistance) {
  Som som(Grid(2, 2), 2);
  Eigen::MatrixXd w(4, 2);
  w << 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0;
  som.set_weights(w);
  Eigen::VectorXd x(2);
  x << 0.9, 0.2;
  const Eigen::VectorXd d = som.distances(x);  // eq. 4-20
  EXPECT_NEAR(d[1], std::sqrt(0.01 + 0.04), 1e-15);
  EXPECT_NEAR(d[2], std::sqrt(0.81 + 0.64), 1e-15);
  EXPECT_EQ(som.bmu(x), 1u);  // eq. 4-21
  const BestTwo b = som.best_two(x);
  EXPECT_EQ(b.first, 1u);
  EXPECT_EQ(b.second, 3u);  // sqrt(0.01 + 0.64) < sqrt(0.81 + 0.04)
  x << 0.5, 0.5;  // a four-way tie goes to the lowest index
  EXPECT_EQ(som.bmu(x), 0u);
}

TEST(SomMap, RejectsNaNAndWrongSizes) {
  Som som(Grid(2, 2), 3);
  Eigen::VectorXd x(3);
  x << 0.1, std::numeric_limits<double>::quiet_NaN(), 0.3;
  try {
    (void)som.bmu(x);
    FAIL() << "NaN accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("input[1] is NaN"), std::string::npos) << e.what();
  }
  x << 0.1, std::numeric_limits<double>::infinity(), 0.3;
  EXPECT_THROW((void)som.bmu(x), std::invalid_argument);
  EXPECT_THROW((void)som.bmu(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(4, 3);
  bad(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(som.set_weights(bad), std::invalid_argument);
}

TEST(SomMap, UpdateIsEquation218WithGaussian212) {
  for (Topology topo : {Topology::Rectangular, Topology::Hexagonal}) {
    Som som(Grid(4, 5, topo), 2);
    Random r(3);
    som.randomize(r);
    const Eigen::MatrixXd before = som.weights();
    Eigen::VectorXd x(2);
    x << 0.3, 0.7;
    const std::size_t c = 7;
    const double eta = 0.08, sigma = 1.7;
    som.update(x, c, eta, sigma);
    for (std::size_t j = 0; j < som.size(); ++j) {
      const double h = std::exp(-som.grid().lateral_distance_sq(j, c) / (2 * sigma * sigma));  // eq. 2-12
      for (int k = 0; k < 2; ++k) {
        const double expected = before(j, k) + eta * h * (x[k] - before(j, k));  // eq. 2-18
        EXPECT_NEAR(som.weights()(j, k), expected, 1e-15) << to_string(topo) << " node " << j;
      }
    }
  }
}

TEST(SomMap, InitialWeightsAreInUnitInterval) {
  Som som(Grid(30, 30), 7);
  Random r(11);
  som.randomize(r);
  EXPECT_GE(som.weights().minCoeff(), 0.0);
  EXPECT_LT(som.weights().maxCoeff(), 1.0);
  EXPECT_GT(som.weights().maxCoeff() - som.weights().minCoeff(), 0.99);
}

Eigen::MatrixXd random_data(int n, int dim, uint64_t seed) {
  Random r(seed);
  Eigen::MatrixXd d(n, dim);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < dim; ++k) d(i, k) = r.uniform01();
  return d;
}

TEST(SomTraining, SameSeedGivesIdenticalMaps) {
  const Eigen::MatrixXd data = random_data(20, 3, 5);
  TrainingOptions opt;
  opt.schedule.epochs = 20;
  opt.schedule.tau_epochs = 20;
  opt.schedule.sigma0 = 4;
  opt.seed = 99;
  Som a(Grid(8, 8), 3), b(Grid(8, 8), 3), c(Grid(8, 8), 3);
  train(a, data, opt);
  train(b, data, opt);
  opt.seed = 100;
  train(c, data, opt);
  EXPECT_TRUE((a.weights().array() == b.weights().array()).all());  // bit for bit
  EXPECT_FALSE((a.weights().array() == c.weights().array()).all());
}

TEST(SomTraining, UpdatesCountEpochsTimesPatterns) {
  const Eigen::MatrixXd data = random_data(9, 7, 1);
  Som som(Grid(5, 5), 7);
  TrainingOptions opt;
  opt.schedule.epochs = 12;
  opt.schedule.sigma0 = 2.5;
  const TrainingResult r = train(som, data, opt);
  EXPECT_EQ(r.updates, 12u * 9u);  // T counts epochs
}

// In the first epochs the broad neighbourhood (sigma0 ~ half the map) pulls the random initial map
// together onto the data's centre, which can raise the QE above that of the random map; from there on
// (checkpoint 5 on) the QE falls as sigma and eta decay. docs/cognition.md says so.
TEST(SomTraining, QuantizationErrorNonIncreasingOverCheckpoints) {
  for (Topology topo : {Topology::Rectangular, Topology::Hexagonal}) {
    const Eigen::MatrixXd data = random_data(50, 7, 2);
    Som som(Grid(12, 12, topo), 7);
    TrainingOptions opt;
    opt.schedule.epochs = 60;
    opt.schedule.tau_epochs = 60;
    opt.schedule.sigma0 = 6;
    opt.checkpoints_epochs = {5, 10, 20, 30, 40, 50, 60};
    const TrainingResult r = train(som, data, opt);
    ASSERT_EQ(r.checkpoints.size(), 7u);
    for (std::size_t i = 1; i < r.checkpoints.size(); ++i) {
      EXPECT_LE(r.checkpoints[i].quantization_error, r.checkpoints[i - 1].quantization_error + 1e-12)
          << to_string(topo) << " epoch " << r.checkpoints[i].epoch;
    }
    EXPECT_LT(r.checkpoints.back().quantization_error, 0.7 * r.checkpoints.front().quantization_error);
  }
}

TEST(SomTraining, RejectsBadData) {
  Som som(Grid(3, 3), 2);
  TrainingOptions opt;
  opt.schedule.epochs = 2;
  opt.schedule.sigma0 = 2;
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, 2);
  d(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(train(som, d, opt), std::invalid_argument);
  EXPECT_THROW(train(som, Eigen::MatrixXd::Zero(3, 3), opt), std::invalid_argument);
  EXPECT_THROW(train(som, Eigen::MatrixXd::Zero(0, 2), opt), std::invalid_argument);
}

TEST(SomQuality, QuantizationErrorIsMeanBmuDistance) {
  Som som(Grid(1, 2), 1);
  Eigen::MatrixXd w(2, 1);
  w << 0.0, 1.0;
  som.set_weights(w);
  Eigen::MatrixXd data(3, 1);
  data << 0.1, 0.8, 0.4;
  EXPECT_NEAR(quantization_error(som, data), (0.1 + 0.2 + 0.4) / 3.0, 1e-15);  // eq. 2-20
}

TEST(SomQuality, TopographicErrorUsesTheStatedAdjacency) {
  // 2x2 map: x's first BMU is node 0 (0,0), its second node 3 (1,1): diagonal.
  Som som(Grid(2, 2), 2);
  Eigen::MatrixXd w(4, 2);
  w << 0.0, 0.0, 5.0, 5.0, 6.0, 6.0, 0.2, 0.0;
  som.set_weights(w);
  Eigen::MatrixXd data(2, 2);
  data << 0.05, 0.0,   // BMUs 0 and 3: diagonal
      5.2, 5.2;        // BMUs 1 and 2: diagonal too
  EXPECT_DOUBLE_EQ(topographic_error(som, data, Adjacency::Lattice), 1.0);  // eq. 2-21, 4-neighbourhood
  EXPECT_DOUBLE_EQ(topographic_error(som, data, Adjacency::Moore), 0.0);    // 8-neighbourhood
  w << 0.0, 0.0, 0.2, 0.0, 6.0, 6.0, 5.0, 5.0;  // now 0 and 1 are first/second: adjacent
  som.set_weights(w);
  Eigen::MatrixXd one(1, 2);
  one << 0.05, 0.0;
  EXPECT_DOUBLE_EQ(topographic_error(som, one), 0.0);
}

TEST(SomQuality, UMatrixAndHits) {
  Som som(Grid(1, 3), 1);
  Eigen::MatrixXd w(3, 1);
  w << 0.0, 1.0, 3.0;
  som.set_weights(w);
  const Eigen::VectorXd u = u_matrix(som);
  EXPECT_DOUBLE_EQ(u[0], 1.0);
  EXPECT_DOUBLE_EQ(u[1], 1.5);
  EXPECT_DOUBLE_EQ(u[2], 2.0);
  Eigen::MatrixXd data(4, 1);
  data << 0.1, 2.9, 2.5, 3.3;
  const auto hits = hit_counts(som, data);
  EXPECT_EQ(hits, (std::vector<std::size_t>{1, 0, 3}));
}

TEST(SomLabels, NodesTakeTheClassOfTheNearestPattern) {
  Som som(Grid(1, 4), 1);
  Eigen::MatrixXd w(4, 1);
  w << 0.0, 0.3, 0.7, 1.0;
  som.set_weights(w);
  Eigen::MatrixXd patterns(2, 1);
  patterns << 0.1, 0.9;
  const auto labels = label_nodes(som, patterns);
  EXPECT_EQ(labels, (std::vector<int>{0, 0, 1, 1}));
  Eigen::VectorXd x(1);
  x << 0.75;
  EXPECT_EQ(classify(som, labels, x), 1);
}

}  // namespace
}  // namespace conbe::som
