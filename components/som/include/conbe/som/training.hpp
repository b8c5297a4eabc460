#pragma once
// Online training of a SOM (§2.1.3, steps 1-5 of §4.2.1).
//
// With `initialize`, the weights are first drawn uniformly in [0, 1) from the seed (Step 1). Then for
// each of T epochs (schedule.hpp) the patterns are presented once each in an order shuffled from the
// same seeded Random (Fisher-Yates, random.hpp); update k (0-based over the whole run) uses
// t = k / N epochs in (2-13) and (2-19), finds the BMU (4-21) and applies (2-18). The same seed, data
// and options give bit-identical weights.

#include "conbe/som/schedule.hpp"
#include "conbe/som/som.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <vector>

namespace conbe::som {

struct TrainingOptions {
  Schedule schedule;
  uint64_t seed = 1;
  bool initialize = true;
  /// Skip lattice rows whose largest factor eta * h of (2-18) is below this (0: exact (2-18)).
  double neighbourhood_floor = 0.0;
  /// Epochs (1..T) after which the QE (2-20) on the training data is recorded; epoch 0 is the
  /// initial map. Empty: none.
  std::vector<int> checkpoints_epochs;
};

struct Checkpoint {
  int epoch = 0;
  double quantization_error = 0.0;
};

struct TrainingResult {
  std::vector<Checkpoint> checkpoints;
  std::size_t updates = 0;
};

/// Called after every epoch (1-based) with the map as it is then.
using EpochObserver = std::function<void(int epoch, const Som& som)>;

/// `data` is N x dim, one pattern per row. Throws std::invalid_argument on empty data, a wrong
/// dimension, non-finite values or an invalid schedule.
TrainingResult train(Som& som, const Eigen::MatrixXd& data, const TrainingOptions& options,
                     const EpochObserver& observer = {});

/// Every epoch 0, 1, 2, 5, 10, 20, 40, 60, 100, 200 ... up to T (the thesis's Figs. 4-19..4-26) plus T.
[[nodiscard]] std::vector<int> thesis_checkpoints(int epochs);

}  // namespace conbe::som
