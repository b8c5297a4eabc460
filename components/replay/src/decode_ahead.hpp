#pragma once
// One camera's frames, decoded ahead of when they are due on a thread of their own. Decoding a
// 640x480 MJPEG frame is most of what replay costs (docs/performance.md); on the spin thread it came
// right after each publish, on the same core as the chain the publish had just woken, and the two
// cameras decoded one after the other. Ahead, each camera decodes on its own thread while the
// chain works, at a lower priority than the chain's threads (nice +kNiceIncrement), so a frame's
// path to the bus is not delayed by the decoding of the next one. A lower priority did not keep the
// decoding off the chain's cores, though (perf sched: a 0.56 ms decode on one core while the next
// stage waited 0.4 ms for the other), so in paced play the next decode also holds off for a while
// after a frame is taken, as long as a decoded frame is still in hand (`hold_after_take`). The
// frames and their order are the FrameSource's, whatever the depth and the hold: only when the
// decoding happens changes.

#include "conbe/dataset/frame_source.hpp"

#include <opencv2/core.hpp>

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace conbe::replay {

struct DecodedFrame {
  conbe::dataset::FrameStatus status = conbe::dataset::FrameStatus::End;
  uint64_t seq = 0;     // the source's, from 0 each pass
  cv::Mat bgr;          // the decoded frame when status is Ok
  std::string problem;  // FrameSource::last_problem
};

class DecodeAhead {
 public:
  /// How much lower than the process's own the decoding thread's priority is (nice increment).
  static constexpr int kNiceIncrement = 5;

  /// Decodes up to `depth` frames of `source` ahead; 0: each frame on the calling thread, in take().
  /// After a take() that leaves a decoded frame waiting, the next decode starts no sooner than
  /// `hold_after_take` later (zero: at once); a take() that leaves none lifts the hold.
  DecodeAhead(std::unique_ptr<conbe::dataset::FrameSource> source, std::size_t depth,
              std::chrono::nanoseconds hold_after_take = std::chrono::nanoseconds::zero());
  ~DecodeAhead();
  DecodeAhead(const DecodeAhead&) = delete;
  DecodeAhead& operator=(const DecodeAhead&) = delete;

  /// The next frame (waits for its decoding). After an End, End again until rewind(). Rethrows what
  /// the source threw while decoding it.
  DecodedFrame take();
  /// Back to frame 0 (a loop's next pass); frames decoded ahead and not taken are dropped.
  void rewind();
  /// A frame buffer taken before and no longer used: the next decode reuses its memory.
  void recycle(cv::Mat buffer);

  [[nodiscard]] const conbe::dataset::CameraStream& stream() const { return stream_; }
  /// FrameSource::decoding at opening (the same on every pass: the same file).
  [[nodiscard]] const std::string& decoding() const { return decoding_; }
  /// Decoded frames waiting to be taken.
  [[nodiscard]] std::size_t frames_ready();

 private:
  DecodedFrame decode_one(cv::Mat buffer);
  /// A recycled buffer, or an empty one (under mutex_ when the thread runs).
  cv::Mat take_spare();
  void run();

  std::unique_ptr<conbe::dataset::FrameSource> source_;
  const conbe::dataset::CameraStream stream_;
  const std::string decoding_;
  const std::size_t depth_;
  const std::chrono::nanoseconds hold_after_take_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<DecodedFrame> ready_;
  std::vector<cv::Mat> spare_;
  std::exception_ptr failure_;  // what decoding threw; take() rethrows it
  bool at_end_ = false;         // the source gave End: nothing more until rewind()
  bool rewind_ = false;
  uint64_t generation_ = 0;     // rewinds so far
  std::chrono::steady_clock::time_point hold_until_;  // no decode starts before (set by take())
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace conbe::replay
