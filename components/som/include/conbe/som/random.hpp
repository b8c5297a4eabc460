#pragma once
// Seeded random numbers whose sequences are the same on every platform.
//
// std::mt19937_64's output is fixed by the C++ standard, but the standard distributions
// (uniform_real_distribution, normal_distribution, shuffle) are implementation-defined. So we draw
// from the raw engine with our own, fully specified distributions:
//   uniform01(): the top 53 bits of one engine output times 2^-53, in [0, 1)
//   index(n):    rejection sampling on one engine output, unbiased, in [0, n)
//   normal():    Box-Muller on two uniform01() draws (uses std::log, std::sqrt, std::cos)
//   shuffle():   Fisher-Yates from the back with index()

#include <cstdint>
#include <random>
#include <vector>

namespace conbe::som {

class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}

  [[nodiscard]] uint64_t next() { return engine_(); }
  [[nodiscard]] double uniform01();
  [[nodiscard]] std::size_t index(std::size_t n);  // n >= 1
  [[nodiscard]] double normal();                   // mean 0, standard deviation 1

  template <class T> void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) {
      const std::size_t j = index(i);
      std::swap(items[i - 1], items[j]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace conbe::som
