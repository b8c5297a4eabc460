#include "conbe/som/training.hpp"

#include "conbe/som/quality.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace conbe::som {

TrainingResult train(Som& som, const Eigen::MatrixXd& data, const TrainingOptions& options,
                     const EpochObserver& observer) {
  options.schedule.validate();
  if (data.rows() == 0) throw std::invalid_argument("SOM training needs at least one pattern");
  if (static_cast<std::size_t>(data.cols()) != som.dim()) {
    throw std::invalid_argument("SOM training data has " + std::to_string(data.cols()) + " columns, the map expects " +
                                std::to_string(som.dim()));
  }
  if (!data.allFinite()) throw std::invalid_argument("SOM training data contain a non-finite value");

  const auto epochs = static_cast<int>(std::lround(options.schedule.epochs));
  const auto n = static_cast<std::size_t>(data.rows());
  Random random(options.seed);
  if (options.initialize) som.randomize(random);  // Step 1: w_j(0) in [0, 1)

  TrainingResult result;
  std::vector<int> checkpoints = options.checkpoints_epochs;
  std::sort(checkpoints.begin(), checkpoints.end());
  auto record = [&](int epoch) {
    if (std::binary_search(checkpoints.begin(), checkpoints.end(), epoch)) {
      result.checkpoints.push_back({epoch, quantization_error(som, data)});
    }
  };
  record(0);

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  Eigen::VectorXd x(data.cols());
  std::size_t k = 0;
  for (int epoch = 1; epoch <= epochs; ++epoch) {
    random.shuffle(order);
    for (const std::size_t i : order) {
      const double t_epochs = static_cast<double>(k) / static_cast<double>(n);  // t advances 1/N per update
      x = data.row(static_cast<Eigen::Index>(i)).transpose();
      const std::size_t c = som.bmu(x);                                  // eq. 4-21
      som.update(x, c, options.schedule.eta(t_epochs), options.schedule.sigma(t_epochs),  // eqs. 2-19, 2-13
                 options.neighbourhood_floor);                          // eq. 2-18
      ++k;
    }
    record(epoch);
    if (observer) observer(epoch, som);
  }
  result.updates = k;
  return result;
}

std::vector<int> thesis_checkpoints(int epochs) {
  std::vector<int> out;
  for (int e : {0, 1, 2, 5, 10, 20, 40, 60, 100, 150, 200, 300, 500, 1000}) {
    if (e <= epochs) out.push_back(e);
  }
  if (out.empty() || out.back() != epochs) out.push_back(epochs);
  return out;
}

}  // namespace conbe::som
