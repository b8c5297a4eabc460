#include "conbe/stall_detector/frame_progress.hpp"

#include <algorithm>
#include <limits>
#include <iomanip>
#include <sstream>

namespace conbe::stall {

FrameProgress::FrameProgress(FrameProgressConfig config) : config_(std::move(config)) {
  for (std::size_t i = 0; i < config_.chain.size(); ++i) stage_index_[config_.chain[i]] = i;
  for (const auto& t : config_.terminal)
    if (const auto it = stage_index_.find(t); it != stage_index_.end()) path_end_ = std::max(path_end_, it->second);
  for (const auto& t : config_.chain) topics_[t];
  for (const auto& t : config_.live) topics_[t];
}

bool FrameProgress::is_entry(const std::string& topic) const {
  return std::find(config_.entry.begin(), config_.entry.end(), topic) != config_.entry.end();
}

bool FrameProgress::is_terminal(const std::string& topic) const {
  return std::find(config_.terminal.begin(), config_.terminal.end(), topic) != config_.terminal.end();
}

void FrameProgress::on_sample(const std::string& topic, double now_s) {
  TopicProgress& t = topics_[topic];
  ++t.count;
  t.last_sample_s = now_s;
}

void FrameProgress::on_frame(const std::string& topic, const std::string& frame_id, uint64_t seq, int64_t stamp_ns,
                             double now_s) {
  on_sample(topic, now_s);
  TopicProgress& t = topics_[topic];
  if (!t.seq || seq > *t.seq || frame_id != t.frame_id || (seq == *t.seq && stamp_ns > t.stamp_ns)) {
    // The newest per topic (by seq, or by stamp for a topic without seqs such as eyes/image); a
    // topic carrying two cameras keeps the one seen last when they differ.
    t.seq = seq;
    t.frame_id = frame_id;
    t.stamp_ns = stamp_ns;
  }
  const auto stage = stage_index_.find(topic);
  if (is_entry(topic)) {
    last_entry_s_ = now_s;
    first_entry_since_terminal_s_.try_emplace(frame_id, now_s);
    auto& recent = recent_[frame_id];
    recent.push_back({seq, stage == stage_index_.end() ? 0 : stage->second});
    while (recent.size() > config_.recent_frames) recent.pop_front();
  } else if (stage != stage_index_.end() && stage->second <= path_end_) {
    // Stages after the end of the chain (motion's targets, which take the features directly) are
    // no measure of how far a frame got through it.
    for (auto& r : recent_[frame_id])
      if (r.seq == seq) r.stage = std::max(r.stage, stage->second);
  }
  if (is_terminal(topic)) {
    auto it = newest_terminal_seq_.find(frame_id);
    if (it == newest_terminal_seq_.end() || seq > it->second) {
      newest_terminal_seq_[frame_id] = seq;
      last_terminal_s_[frame_id] = now_s;
      first_entry_since_terminal_s_.erase(frame_id);
    }
  }
}

std::optional<std::pair<std::string, double>> FrameProgress::longest_behind() const {
  std::optional<std::pair<std::string, double>> longest;
  for (const auto& [camera, since_s] : first_entry_since_terminal_s_) {
    if (!last_terminal_s_.count(camera) && !last_terminal_s_.empty()) continue;  // never reaches the end
    if (!longest || since_s < longest->second) longest = {camera, since_s};
  }
  return longest;
}

std::optional<double> FrameProgress::behind_for_s(double now_s) const {
  const auto longest = longest_behind();
  return longest ? std::optional<double>(now_s - longest->second) : std::nullopt;
}

std::optional<std::string> FrameProgress::check(double now_s) const {
  if (!last_entry_s_) return std::nullopt;  // nothing entered yet: nothing can be stuck
  const double n = config_.stall_after_s;
  // Frames: some entered after the last that reached the end, longer ago than the limit.
  if (const auto longest = longest_behind(); longest && now_s - longest->second > n) {
    const auto& [camera, since_s] = *longest;
    const auto last = last_terminal_s_.find(camera);
    std::ostringstream why;
    why << std::fixed << std::setprecision(1) << "no new " << camera << " frame reached ";
    for (std::size_t i = 0; i < config_.terminal.size(); ++i) why << (i ? " or " : "") << config_.terminal[i];
    why << " for " << (now_s - (last == last_terminal_s_.end() ? since_s : last->second))
        << " s while its frames kept entering";
    return report(why.str());
  }
  // Liveness: a live topic silent while frames enter.
  if (now_s - *last_entry_s_ <= n) {
    for (const auto& topic : config_.live) {
      const TopicProgress& t = topics_.at(topic);
      const double since = t.count > 0 ? t.last_sample_s : std::numeric_limits<double>::quiet_NaN();
      const bool silent = t.count > 0 && now_s - since > n;
      if (silent) {
        std::ostringstream why;
        why << std::fixed << std::setprecision(1) << topic << " published nothing for " << (now_s - since)
            << " s while frames kept entering";
        return report(why.str());
      }
    }
  }
  return std::nullopt;
}

std::string FrameProgress::report(const std::string& why) const {
  std::ostringstream s;
  s << "stall: " << why << ";";
  // Per camera: the newest frame on each stage that carries it, and where the newest entered frame stopped.
  for (const auto& [camera, recent] : recent_) {
    if (recent.empty()) continue;
    // A camera whose frames never reach the end (the head's) is not what stalled.
    if (!last_terminal_s_.empty() && !last_terminal_s_.count(camera)) continue;
    s << " " << camera << ":";
    for (const auto& topic : config_.chain) {
      const TopicProgress& t = topics_.at(topic);
      if (t.seq && t.frame_id == camera) s << " " << topic << " #" << *t.seq;
    }
    s << "; last stage reached by frame";
    for (const auto& r : recent) s << " #" << r.seq << " " << config_.chain.at(r.stage);
    s << ";";
  }
  return s.str();
}

std::string FrameProgress::progress_line() const {
  std::ostringstream s;
  s << "progress";
  auto one = [&](const std::string& topic) {
    const TopicProgress& t = topics_.at(topic);
    s << " " << topic << "=" << t.count << ":" << (t.seq ? std::to_string(*t.seq) : "-") << ":" << t.stamp_ns;
  };
  for (const auto& topic : config_.chain) one(topic);
  for (const auto& topic : config_.live)
    if (!stage_index_.count(topic)) one(topic);
  return s.str();
}

}  // namespace conbe::stall
