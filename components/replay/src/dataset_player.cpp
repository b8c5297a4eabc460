#include "dataset_player.hpp"

#include <algorithm>
#include <stdexcept>

namespace conbe::replay {

using conbe::dataset::FrameStatus;

DatasetPlayer::DatasetPlayer(const conbe::dataset::Manifest& manifest, const std::vector<std::string>& cameras,
                             const conbe::vision::VisionConfig& vision, bool loop, int64_t max_pixels,
                             conbe::vision::FrameDecode decode, std::size_t read_ahead, double paced_speed)
    : loop_(loop) {
  for (const auto& name : cameras) {
    const bool known = std::any_of(manifest.cameras.begin(), manifest.cameras.end(), [&](const auto& c) { return c.name == name; });
    if (!known) throw std::runtime_error("dataset '" + manifest.name + "' has no camera '" + name + "'");
  }
  for (const auto& c : manifest.cameras) {
    if (!cameras.empty() && std::find(cameras.begin(), cameras.end(), c.name) == cameras.end()) continue;
    Stream s;
    // A third of a frame period: the chain is done with a frame in 2-3 ms of its 33 (p50, 30 Hz),
    // and the frame decoded next is due a period after the one still in hand.
    const auto hold = paced_speed > 0 ? std::chrono::nanoseconds(static_cast<int64_t>(1e9 / c.rate_hz / paced_speed / 3))
                                      : std::chrono::nanoseconds::zero();
    s.frames = std::make_unique<DecodeAhead>(
        std::make_unique<conbe::dataset::FrameSource>(manifest, c, max_pixels, decode,
                                                      conbe::vision::ImageSize{vision.width_px, vision.height_px}),
        read_ahead, hold);
    s.processor = std::make_unique<conbe::vision::CameraFrameProcessor>(c.name, c.frame_id, vision);
    streams_.push_back(std::move(s));
    if (frames_per_pass_ >= 0) frames_per_pass_ = c.frames >= 0 ? frames_per_pass_ + c.frames : -1;
  }
  for (std::size_t i = 0; i < streams_.size(); ++i) fill(streams_[i], i);
  if (std::all_of(streams_.begin(), streams_.end(), [](const Stream& s) { return s.ended; }))
    throw std::runtime_error("dataset '" + manifest.name + "' (" + manifest.folder + ") is empty: no frames");
}

void DatasetPlayer::fill(Stream& s, std::size_t index) {
  if (s.pending || s.ended) return;
  DecodedFrame d = s.frames->take();
  if (d.status == FrameStatus::End) {
    s.ended = true;
    return;
  }
  PlayedFrame f;
  f.camera = index;
  f.status = d.status;
  ++s.frames_seen;
  f.seq = d.seq + s.seq_offset;
  f.stamp_ns = s.frames->stream().stamp_ns(d.seq) + stamp_offset_ns_;
  f.problem = std::move(d.problem);
  s.pending = std::move(f);
  s.pending_image = std::move(d.bgr);
}

bool DatasetPlayer::restart() {
  // Next pass: stamps continue after the longest camera's last frame period, seqs after its count.
  int64_t pass_ns = 0;
  for (auto& s : streams_) {
    if (s.frames_seen == 0) return false;  // a camera with no frames at all: nothing to loop
    const auto& c = s.frames->stream();
    pass_ns = std::max(pass_ns, c.stamp_ns(s.frames_seen) - c.start_stamp_ns);
  }
  stamp_offset_ns_ += pass_ns;
  for (std::size_t i = 0; i < streams_.size(); ++i) {
    Stream& s = streams_[i];
    s.seq_offset += s.frames_seen;
    s.frames_seen = 0;
    s.ended = false;
    s.frames->rewind();
    s.processor->reset();
    fill(s, i);
  }
  ++loops_;
  return true;
}

void DatasetPlayer::continue_after(int64_t last_stamp_ns, const std::map<std::string, uint64_t>& last_seq) {
  // The first frame of the dataset (any camera) goes one frame period (the slowest camera's) after
  // the last stamp published.
  int64_t first_ns = INT64_MAX, period_ns = 0;
  for (const auto& s : streams_) {
    const auto& c = s.frames->stream();
    first_ns = std::min(first_ns, c.start_stamp_ns);
    period_ns = std::max(period_ns, c.stamp_ns(1) - c.stamp_ns(0));
  }
  const int64_t shift_ns = last_stamp_ns + period_ns - first_ns - stamp_offset_ns_;
  stamp_offset_ns_ += shift_ns;
  for (auto& s : streams_) {
    const auto it = last_seq.find(s.frames->stream().name);
    const uint64_t seq_shift = it == last_seq.end() ? 0 : it->second + 1 - s.seq_offset;
    s.seq_offset += seq_shift;
    if (s.pending) {  // read ahead at construction
      s.pending->stamp_ns += shift_ns;
      s.pending->seq += seq_shift;
    }
  }
}

std::optional<int64_t> DatasetPlayer::peek_stamp_ns() {
  std::optional<int64_t> best;
  for (std::size_t i = 0; i < streams_.size(); ++i) {
    fill(streams_[i], i);
    if (streams_[i].pending && (!best || streams_[i].pending->stamp_ns < *best)) best = streams_[i].pending->stamp_ns;
  }
  if (!best && loop_ && restart()) return peek_stamp_ns();
  return best;
}

std::optional<std::size_t> DatasetPlayer::peek_camera() {
  if (!peek_stamp_ns()) return std::nullopt;
  std::size_t pick = streams_.size();
  for (std::size_t i = 0; i < streams_.size(); ++i)
    if (streams_[i].pending && (pick == streams_.size() || streams_[i].pending->stamp_ns < streams_[pick].pending->stamp_ns))
      pick = i;  // strict <: ties go to the camera listed first
  return pick;
}

std::optional<PlayedFrame> DatasetPlayer::next() {
  const auto pick = peek_camera();
  if (!pick) return std::nullopt;
  Stream& s = streams_[*pick];
  PlayedFrame f = std::move(*s.pending);
  s.pending.reset();
  s.frames->recycle(std::move(s.image));
  s.image = std::move(s.pending_image);  // leaves pending_image empty
  if (f.status == FrameStatus::Ok) {
    f.features = s.processor->process(s.image, f.seq, f.stamp_ns);
  } else {
    (f.status == FrameStatus::Missing ? missing_ : corrupt_)++;
    s.processor->reset();  // a gap: "moved" restarts from the next good frame
  }
  return f;
}

}  // namespace conbe::replay
