#pragma once
// OpenCV's own worker threads, off. The vision works on 80x60 frames (the thesis's size), where
// handing a resize or a labelling to TBB's workers costs more than it saves: in the sim robot's
// replay, TBB's workers spinning for work (libtbb, sched_yield) were 5-6 % of the process, and
// without them the whole robot's frame -> bus p50 went from 2.4 to 1.9 ms (docs/performance.md).
// A process that runs the vision (conbe-replay, conbe-camera) calls this once, before any frame.

namespace conbe::vision {

/// cv::setNumThreads(0): every OpenCV function runs on the thread that calls it. Results are the
/// same (OpenCV's parallel loops split rows, never change what each row computes).
void run_opencv_on_calling_threads();

}  // namespace conbe::vision
