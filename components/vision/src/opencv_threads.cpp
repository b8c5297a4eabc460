#include "conbe/vision/opencv_threads.hpp"

#include <opencv2/core/utility.hpp>

namespace conbe::vision {

void run_opencv_on_calling_threads() { cv::setNumThreads(0); }

}  // namespace conbe::vision
