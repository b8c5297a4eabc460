// conbe::vision::run_opencv_on_calling_threads: after it, OpenCV's parallel loops (resize, the
// blob labelling) run on the calling thread, not on TBB's workers.
#include "conbe/vision/opencv_threads.hpp"

#include <gtest/gtest.h>
#include <opencv2/core/utility.hpp>

#include <mutex>
#include <set>
#include <thread>

namespace {

/// The threads a 64-stripe parallel loop ran its stripes on.
std::set<std::thread::id> threads_of_a_parallel_loop() {
  std::mutex mutex;
  std::set<std::thread::id> ids;
  cv::parallel_for_(cv::Range(0, 64), [&](const cv::Range&) {
    // Long enough that idle workers would take stripes if they were allowed to.
    volatile double x = 0;
    for (int i = 0; i < 200000; ++i) x = x + i;
    std::lock_guard lock(mutex);
    ids.insert(std::this_thread::get_id());
  }, 64);
  return ids;
}

TEST(OpenCvThreads, ParallelLoopsRunOnTheCallingThreadOnly) {
  conbe::vision::run_opencv_on_calling_threads();
  const auto ids = threads_of_a_parallel_loop();
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
}

}  // namespace
