#include "conbe/report/timeline_assembler.hpp"

namespace conbe::report {

namespace {
constexpr uint8_t kMotivation = 1, kDopamine = 2, kFactors = 4, kEmotion = 8, kBehavior = 16;
constexpr uint8_t kAll = kMotivation | kDopamine | kFactors | kEmotion | kBehavior;
}  // namespace

TimelineAssembler::Pending& TimelineAssembler::at(uint64_t seq, uint8_t bit) {
  Pending& p = pending_[seq];
  p.row.seq = seq;
  p.parts |= bit;
  return p;
}

void TimelineAssembler::add(uint64_t seq, const MotivationPart& part) {
  auto& r = at(seq, kMotivation).row;
  r.stamp_s = part.stamp_s;
  r.motivation = part.value;
  r.motivation_slope = part.slope;
}

void TimelineAssembler::add(uint64_t seq, const DopaminePart& part) {
  auto& r = at(seq, kDopamine).row;
  r.dopamine_positive = part.positive;
  r.dopamine_negative = part.negative;
  r.dopamine_total = part.total;
}

void TimelineAssembler::add(uint64_t seq, const FactorsPart& part) {
  auto& r = at(seq, kFactors).row;
  r.affective = part.affective;
  r.behavioral = part.behavioral;
}

void TimelineAssembler::add(uint64_t seq, const EmotionPart& part) {
  auto& r = at(seq, kEmotion).row;
  r.emotion_p = part.p;
  r.expressed = part.expressed;
}

void TimelineAssembler::add(uint64_t seq, const BehaviorPart& part) {
  auto& r = at(seq, kBehavior).row;
  r.behavior_p = part.p;
  r.selected = part.selected;
}

std::vector<TimelineRow> TimelineAssembler::take_complete() {
  std::vector<TimelineRow> out;
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (it->second.parts == kAll) {
      last_complete_ = std::max(last_complete_, static_cast<int64_t>(it->first));
      out.push_back(std::move(it->second.row));
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

std::size_t TimelineAssembler::incomplete() const { return pending_.size(); }

}  // namespace conbe::report
