#include "decode_ahead.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>

namespace conbe::replay {

using conbe::dataset::FrameStatus;

DecodeAhead::DecodeAhead(std::unique_ptr<conbe::dataset::FrameSource> source, std::size_t depth,
                         std::chrono::nanoseconds hold_after_take)
    : source_(std::move(source)),
      stream_(source_->stream()),
      decoding_(source_->decoding()),
      depth_(depth),
      hold_after_take_(hold_after_take) {
  if (depth_ > 0) thread_ = std::thread([this] { run(); });
}

DecodeAhead::~DecodeAhead() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

DecodedFrame DecodeAhead::decode_one(cv::Mat buffer) {
  DecodedFrame f;
  f.bgr = std::move(buffer);
  f.status = source_->next(f.bgr, f.seq);
  if (f.status != FrameStatus::Ok) f.bgr.release();
  f.problem = source_->last_problem();
  return f;
}

cv::Mat DecodeAhead::take_spare() {
  if (spare_.empty()) return {};
  cv::Mat buffer = std::move(spare_.back());
  spare_.pop_back();
  return buffer;
}

DecodedFrame DecodeAhead::take() {
  if (depth_ == 0) {
    if (at_end_) return DecodedFrame{};
    DecodedFrame f = decode_one(take_spare());
    at_end_ = f.status == FrameStatus::End;
    return f;
  }
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !ready_.empty() || failure_ || (at_end_ && !rewind_); });
  if (!ready_.empty()) {
    DecodedFrame f = std::move(ready_.front());
    ready_.pop_front();
    // With a frame still in hand the next decode can wait; with none, the next take() needs it.
    hold_until_ = ready_.empty() ? std::chrono::steady_clock::time_point() : std::chrono::steady_clock::now() + hold_after_take_;
    lock.unlock();
    changed_.notify_all();  // room for the next
    return f;
  }
  if (failure_) std::rethrow_exception(failure_);
  return DecodedFrame{};  // End, as the source said
}

void DecodeAhead::rewind() {
  if (depth_ == 0) {
    source_->rewind();
    at_end_ = false;
    return;
  }
  {
    std::lock_guard lock(mutex_);
    for (auto& f : ready_)
      if (!f.bgr.empty()) spare_.push_back(std::move(f.bgr));
    ready_.clear();
    failure_ = nullptr;  // the source is opened again
    rewind_ = true;
    ++generation_;  // a frame decoding now is of the pass before: dropped when it is done
  }
  changed_.notify_all();
  // Until the thread has rewound, take() waits (at_end_ && !rewind_ is false, ready_ is empty).
}

std::size_t DecodeAhead::frames_ready() {
  std::lock_guard lock(mutex_);
  return ready_.size();
}

void DecodeAhead::recycle(cv::Mat buffer) {
  if (buffer.empty()) return;
  std::lock_guard lock(mutex_);
  if (spare_.size() < depth_ + 1) spare_.push_back(std::move(buffer));
}

void DecodeAhead::run() {
  // Below the chain's threads: on a 2-core machine the decoding of the next frame must not take a
  // core from the frame that was just published. A process may always lower its own priority.
  errno = 0;
  const int nice_now = getpriority(PRIO_PROCESS, static_cast<id_t>(gettid()));
  if (errno == 0) (void)setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), nice_now + kNiceIncrement);
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || rewind_ || (!at_end_ && !failure_ && ready_.size() < depth_); });
    if (stopping_) return;
    if (!rewind_ && std::chrono::steady_clock::now() < hold_until_) {
      // The frame just taken is on its way through the chain: let it have the cores. A take() may
      // move the hold on or lift it, so look again once it ends.
      changed_.wait_until(lock, hold_until_, [this] { return stopping_ || rewind_ || std::chrono::steady_clock::now() >= hold_until_; });
      continue;
    }
    const bool rewinding = rewind_;
    const uint64_t generation = generation_;
    cv::Mat buffer = rewinding ? cv::Mat() : take_spare();
    lock.unlock();
    // Outside the lock: take() and recycle() go on while a frame decodes.
    DecodedFrame f;
    std::exception_ptr failure;
    try {
      if (rewinding) source_->rewind();
      else f = decode_one(std::move(buffer));
    } catch (...) {
      failure = std::current_exception();
    }
    lock.lock();
    if (generation != generation_ && !rewinding) {
      if (!f.bgr.empty()) spare_.push_back(std::move(f.bgr));
      continue;
    }
    if (failure) {
      failure_ = failure;
      if (rewinding) rewind_ = false;  // tried once: take() reports why it failed
    } else if (rewinding) {
      rewind_ = false;
      at_end_ = false;
      continue;
    } else if (f.status == FrameStatus::End) {
      at_end_ = true;
    } else {
      ready_.push_back(std::move(f));
    }
    lock.unlock();
    changed_.notify_all();
    lock.lock();
  }
}

}  // namespace conbe::replay
