#include "conbe/hw_dynamixel/driver.hpp"

#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/status_error2.hpp"
#include "conbe/hw_dynamixel/wire_timing.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

namespace conbe::hw {

const char* to_string(TargetResult r) {
  switch (r) {
    case TargetResult::Accepted: return "accepted";
    case TargetResult::Clamped: return "clamped";
    case TargetResult::RejectedNotFinite: return "rejected: a value is NaN or infinite";
    case TargetResult::RejectedUnknownJoint: return "rejected: unknown joint";
    case TargetResult::RejectedSizes: return "rejected: field sizes differ";
    case TargetResult::RejectedNegative: return "rejected: negative speed or torque ratio";
    case TargetResult::NotActive: return "ignored: the bus is not active";
    case TargetResult::RejectedStale: return "refused: derived from a frame older than the watchdog timeout";
  }
  return "?";
}

const char* to_string(StartResult r) {
  switch (r) {
    case StartResult::Ok: return "ok";
    case StartResult::NoReply: return "a servo does not answer";
    case StartResult::WrongModel: return "wrong model number";
    case StartResult::BadLimits: return "bad limits";
    case StartResult::BusError: return "bus error";
    case StartResult::OutsideLimits: return "a servo is outside its joint's limits";
    case StartResult::WrongMode: return "a servo is not in a position mode";
    case StartResult::HardwareError: return "a servo reports a hardware error";
  }
  return "?";
}

const char* to_string(TorqueOffReason r) {
  switch (r) {
    case TorqueOffReason::None: return "none";
    case TorqueOffReason::NotActive: return "not active";
    case TorqueOffReason::Watchdog: return "watchdog";
    case TorqueOffReason::Overheating: return "overheating";
    case TorqueOffReason::Overload: return "overload";
    case TorqueOffReason::Shutdown: return "shutdown";
    case TorqueOffReason::ElectricalShock: return "electrical shock";
    case TorqueOffReason::HardwareError: return "hardware error";
  }
  return "?";
}

namespace {
std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

std::string who(const ServoConfig& c) {
  return "servo id " + std::to_string(c.id) + " (" + c.joint + ", " + std::string(c.model->name) + ")";
}

std::string hex(unsigned v) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  return std::string("0x") + kDigits[(v >> 4) & 0xF] + kDigits[v & 0xF];
}

const char* mode_name(uint8_t mode) {
  switch (mode) {
    case 0: return "current";
    case 1: return "velocity";
    case 3: return "position";
    case 4: return "extended position";
    case 5: return "current-based position";
    case 16: return "PWM";
  }
  return "unknown";
}

/// The registers' bytes of one servo's part of a SYNC_WRITE of `block`.
void put_field(std::vector<uint8_t>& data, Block block, Register r, uint32_t value) {
  if (!block.contains(r)) return;
  for (unsigned i = 0; i < r.size; ++i) data[r.address - block.address + i] = static_cast<uint8_t>(value >> (8 * i));
}

/// The torque-off reason for a 2.0 hardware error: the most severe bit first.
TorqueOffReason reason_for(uint8_t hardware_error) {
  using p2::HardwareErrorBit;
  if (p2::has(hardware_error, HardwareErrorBit::ElectricalShock)) return TorqueOffReason::ElectricalShock;
  if (p2::has(hardware_error, HardwareErrorBit::Overheating)) return TorqueOffReason::Overheating;
  if (p2::has(hardware_error, HardwareErrorBit::Overload)) return TorqueOffReason::Overload;
  return TorqueOffReason::HardwareError;
}
}  // namespace

Driver::Driver(Bus& bus, std::vector<ServoConfig> servos, std::map<std::string, JointLimits> limits,
               DriverOptions options, std::function<int64_t()> wall_clock_ns)
    : bus_(bus), options_(options), wall_clock_ns_(std::move(wall_clock_ns)) {
  for (ServoConfig& c : servos) {
    Joint j;
    j.cfg = c;
    // Joint-space limits: joints.yaml, narrowed by the bus config's own. Without either, the servo's
    // whole range.
    const double half_range = c.model->range_rad / 2;
    JointLimits l{-half_range, half_range, c.model->no_load_speed_rad_s, 0.0};
    if (auto it = limits.find(c.joint); it != limits.end()) l = it->second;
    if (c.min_rad) l.min_rad = std::max(l.min_rad, *c.min_rad);
    if (c.max_rad) l.max_rad = std::min(l.max_rad, *c.max_rad);
    if (c.max_velocity_rad_s) l.max_velocity_rad_s = std::min(l.max_velocity_rad_s, *c.max_velocity_rad_s);
    l.max_velocity_rad_s = std::min(l.max_velocity_rad_s, c.model->no_load_speed_rad_s);
    j.limits = l;
    j.reading.name = c.joint;
    j.reading.id = c.id;
    j.reading.model_number = c.model->model_number;
    joints_.push_back(std::move(j));
  }
  pending_.resize(joints_.size());
}

double Driver::servo_to_joint_rad(const Joint& j, int32_t ticks) const {
  return j.cfg.direction * (j.cfg.model->position_rad(ticks) - j.cfg.offset_rad);
}

uint16_t Driver::joint_to_ticks(const Joint& j, double joint_rad) const {
  const double clamped = std::clamp(joint_rad, j.limits.min_rad, j.limits.max_rad);
  const uint16_t t = j.cfg.model->position_ticks(j.cfg.offset_rad + j.cfg.direction * clamped);
  return std::clamp(t, j.min_ticks, j.max_ticks);
}

Driver::Joint* Driver::find_joint(const std::string& name) {
  for (Joint& j : joints_)
    if (j.cfg.joint == name) return &j;
  return nullptr;
}

TxResult Driver::startup_read(uint8_t id, uint16_t address, uint16_t length, Reply& reply) {
  // Start-up is not time-critical, and one lost or corrupted reply must not fail it (nor a refusal
  // on 2.0, whose error status carries no data): each READ is tried ping_attempts times, as the PING.
  TxResult r = TxResult::Timeout;
  for (int attempt = 0; attempt < std::max(1, options_.ping_attempts); ++attempt) {
    r = bus_.read(id, address, length, reply);
    if (r == TxResult::IoError || (r == TxResult::Ok && !refused(reply))) return r;
    if (r == TxResult::Ok) r = TxResult::ServoError;
  }
  return r;
}

bool Driver::refused(const Reply& reply) const {
  // 1.0's error bits report the servo's state as much as the instruction's fate: only 2.0's error
  // number says "not done".
  return bus_.protocol() == Protocol::V2 && p2::error_number(reply.error) != p2::StatusError::None;
}

void Driver::event(const std::string& text) {
  std::lock_guard lock(mutex_);
  if (events_.size() < 1000) events_.push_back(text);
}

std::vector<std::string> Driver::take_events() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  out.swap(events_);
  return out;
}

DriverStats Driver::stats() const {
  DriverStats s = stats_;
  std::lock_guard lock(mutex_);
  s.targets_accepted = targets_accepted_;
  s.targets_rejected = targets_rejected_;
  s.targets_clamped = targets_clamped_;
  s.targets_stale = targets_stale_;
  return s;
}

StartResult Driver::configure(std::string& message) {
  const WideMargin wide(bus_, options_.startup_margin_s);
  for (Joint& j : joints_)
    if (const StartResult r = configure_joint(j, message); r != StartResult::Ok) return r;
  message = "ok";
  return StartResult::Ok;
}

StartResult Driver::configure_joint(Joint& j, std::string& message) {
  const ServoConfig& c = j.cfg;
  const ControlTableLayout& t = table();
  Reply reply;
  if (c.model->protocol() != bus_.protocol()) {
    message = who(c) + " speaks Protocol " + std::to_string(protocol_number(c.model->protocol())) +
              ", but the bus is configured for Protocol " + std::to_string(protocol_number(bus_.protocol())) +
              " (protocol: in hw_dynamixel.yaml): refusing to drive it";
    return StartResult::WrongModel;
  }
  TxResult r = TxResult::Timeout;
  for (int attempt = 0; attempt < std::max(1, options_.ping_attempts) && r != TxResult::Ok; ++attempt)
    r = bus_.ping(c.id, reply);
  if (r != TxResult::Ok) {
    message = who(c) + " does not answer PING (" + to_string(r) + "): check power, wiring, id, baud rate and protocol";
    return r == TxResult::IoError ? StartResult::BusError : StartResult::NoReply;
  }
  if (startup_read(c.id, t.model_number.address, t.model_number.size, reply) != TxResult::Ok) {
    message = who(c) + ": cannot read its model number";
    return StartResult::NoReply;
  }
  if (bus_.last_reply_was_echo()) {
    message = who(c) + ": the reply to READ (model number) is our own request, byte for byte: the port echoes "
              "what it is sent (a half-duplex adapter without echo cancellation: set echo: true; or a loopback "
              "or a terminal, not a Dynamixel bus)";
    return StartResult::BusError;
  }
  const uint16_t model = make_word(reply.params[0], reply.params[1]);
  if (model != c.model->model_number) {
    const ServoModel* found = find_model(model);
    message = "servo id " + std::to_string(c.id) + " (" + c.joint + ") reports model number " +
              std::to_string(model) + (found ? " (" + std::string(found->name) + ")" : std::string(" (unknown)")) +
              ", but the config says " + std::string(c.model->name) + " (model number " +
              std::to_string(c.model->model_number) + "): refusing to drive it";
    return StartResult::WrongModel;
  }
  if (startup_read(c.id, t.status_return_level.address, 1, reply) != TxResult::Ok) {
    message = who(c) + ": cannot read its status return level";
    return StartResult::NoReply;
  }
  bus_.set_status_return_level(c.id, reply.params[0]);
  bool position_limits_apply = true;
  if (t.operating_mode.exists()) {
    if (startup_read(c.id, t.operating_mode.address, 1, reply) != TxResult::Ok) {
      message = who(c) + ": cannot read its operating mode";
      return StartResult::NoReply;
    }
    const uint8_t mode = reply.params[0];
    if (mode != xreg::kPositionMode && mode != xreg::kExtendedPositionMode) {
      message = who(c) + " is in operating mode " + std::to_string(mode) + " (" + mode_name(mode) +
                "): refusing to drive it as a joint; set Operating Mode (11) to 3 (position) or 4 (extended "
                "position) with its torque off";
      return StartResult::WrongMode;
    }
    // Extended position mode ignores the position limit registers: joints.yaml alone bounds it.
    position_limits_apply = mode == xreg::kPositionMode;
  }
  if (t.hardware_error_status.exists()) {
    if (startup_read(c.id, t.hardware_error_status.address, 1, reply) != TxResult::Ok) {
      message = who(c) + ": cannot read its hardware error status";
      return StartResult::NoReply;
    }
    j.reading.hardware_error = reply.params[0];
    if (reply.params[0] != 0) {
      message = who(c) + " reports a hardware error: " + p2::describe_hardware_error(reply.params[0]) +
                " (Hardware Error Status " + hex(reply.params[0]) +
                "): refusing to drive it; find the cause, then reboot it (REBOOT instruction or power cycle)";
      return StartResult::HardwareError;
    }
  }
  // 2.0: the goal PWM is the torque ratio of the servo's own PWM limit (36), which its owner may
  // have lowered from the factory's 885 (100 %): a goal PWM above it is refused (data limit error).
  // 1.0's torque limit (34) is always 0..1023.
  j.torque_full_scale = c.model->torque_full_scale;
  if (t.protocol == Protocol::V2) {
    if (startup_read(c.id, t.max_torque.address, t.max_torque.size, reply) != TxResult::Ok) {
      message = who(c) + ": cannot read its PWM limit";
      return StartResult::NoReply;
    }
    j.torque_full_scale = make_word(reply.params[0], reply.params[1]);
    if (j.torque_full_scale == 0 || j.torque_full_scale > c.model->torque_full_scale) {
      message = who(c) + ": PWM limit (" + std::to_string(t.max_torque.address) + ") is " +
                std::to_string(j.torque_full_scale) + ": refusing to drive it (0 gives no torque; the range is 1.." +
                std::to_string(c.model->torque_full_scale) + ")";
      return StartResult::BadLimits;
    }
  }
  // Angle (position) limits: one READ spanning both registers.
  const uint16_t from = std::min(t.min_position_limit.address, t.max_position_limit.address);
  const Block span{from, static_cast<uint16_t>(std::max(t.min_position_limit.end(), t.max_position_limit.end()) - from)};
  if (const TxResult rr = startup_read(c.id, span.address, span.length, reply); rr != TxResult::Ok) {
    message = who(c) + ": cannot read its angle limits (" + to_string(rr) + ")";
    return StartResult::NoReply;
  }
  uint32_t lo = field(reply.params.data(), span, t.min_position_limit);
  uint32_t hi = field(reply.params.data(), span, t.max_position_limit);
  if (t.protocol == Protocol::V1 && lo == 0 && hi == 0) {
    message = who(c) + " is in wheel mode (both angle limits 0): refusing to drive it as a joint";
    return StartResult::BadLimits;
  }
  if (!position_limits_apply) {
    lo = 0;
    hi = c.model->max_position_ticks;
  }
  if (lo >= hi || hi > c.model->max_position_ticks) {
    message = who(c) + ": angle limits CW " + std::to_string(lo) + " / CCW " + std::to_string(hi) + " make no range";
    return StartResult::BadLimits;
  }
  j.min_ticks = static_cast<uint16_t>(lo);
  j.max_ticks = static_cast<uint16_t>(hi);
  // Narrow the joint-space limits to what the servo allows (direction may swap the ends).
  const double a = servo_to_joint_rad(j, j.min_ticks), b = servo_to_joint_rad(j, j.max_ticks);
  j.limits.min_rad = std::max(j.limits.min_rad, std::min(a, b));
  j.limits.max_rad = std::min(j.limits.max_rad, std::max(a, b));
  if (j.limits.min_rad > j.limits.max_rad) {
    message = who(c) + ": the configured range lies outside the servo's angle limits";
    return StartResult::BadLimits;
  }
  // Return delay: read, and written only when it differs (on 2.0 it is EEPROM, writable only with
  // the torque off: a re-run after a reopened port finds it set already).
  if (startup_read(c.id, t.return_delay.address, 1, reply) != TxResult::Ok) {
    message = who(c) + ": cannot read its return delay";
    return StartResult::NoReply;
  }
  uint8_t delay_units = reply.params[0];
  if (options_.return_delay_s && ServoModel::return_delay_units(*options_.return_delay_s) != delay_units) {
    delay_units = ServoModel::return_delay_units(*options_.return_delay_s);
    bool written = false;
    for (int attempt = 0; attempt < std::max(1, options_.ping_attempts) && !written; ++attempt)
      written = bus_.write_byte(c.id, t.return_delay.address, delay_units, reply) == TxResult::Ok && !refused(reply);
    if (!written) {
      message = who(c) + ": cannot set its return delay";
      return StartResult::NoReply;
    }
  }
  bus_.set_return_delay_s(c.id, ServoModel::return_delay_s(delay_units));
  j.reading.min_rad = j.limits.min_rad;
  j.reading.max_rad = j.limits.max_rad;
  return StartResult::Ok;
}

StartResult Driver::activate(Clock::time_point now, std::string& message) {
  const WideMargin wide(bus_, options_.startup_margin_s);
  // 1. Where is each servo? That is its first goal. Outside its joint's limits (more than a tick:
  // the reading's resolution) it is refused, or brought in at the creep speed: never at full speed.
  std::vector<std::string> creep_events;
  for (Joint& j : joints_) {
    TxResult r = TxResult::Timeout;
    for (int attempt = 0; attempt < std::max(1, options_.ping_attempts) && r != TxResult::Ok && r != TxResult::IoError; ++attempt)
      r = read_state(j);
    if (r != TxResult::Ok) {
      message = who(j.cfg) + ": cannot read its present position";
      return r == TxResult::IoError ? StartResult::BusError : StartResult::NoReply;
    }
    const double p = j.reading.position_rad, tol = j.cfg.model->rad_per_tick();
    const bool outside = p < j.limits.min_rad - tol || p > j.limits.max_rad + tol;
    if (outside && options_.start_outside_limits == StartOutsideLimits::Refuse) {
      message = j.cfg.joint + " (servo id " + std::to_string(j.cfg.id) + ") is at " + fixed(p, 3) +
                " rad, outside its limits [" + fixed(j.limits.min_rad, 3) + ", " + fixed(j.limits.max_rad, 3) +
                "] rad: refusing to start (move it into range with its torque off, or set start_outside_limits: creep "
                "to bring it in at creep_speed_rad_s)";
      return StartResult::OutsideLimits;
    }
    j.creeping = outside;
    j.creep_units = j.cfg.model->moving_speed_units(std::min(options_.creep_speed_rad_s, j.limits.max_velocity_rad_s));
    if (outside)
      creep_events.push_back(j.cfg.joint + " is at " + fixed(p, 3) + " rad, outside its limits [" +
                             fixed(j.limits.min_rad, 3) + ", " + fixed(j.limits.max_rad, 3) + "] rad: bringing it in at " +
                             fixed(j.cfg.model->moving_speed_rad_s(j.creep_units), 3) + " rad/s");
    j.goal.position_ticks = joint_to_ticks(j, p);  // clamped: the nearest limit
    j.goal.speed_units = j.cfg.model->moving_speed_units(j.limits.max_velocity_rad_s);
    j.goal.torque_units = ServoModel::torque_units(j.cfg.torque_limit_ratio, j.torque_full_scale);
    j.torque_written.reset();
    j.last_target = now;
    refresh_reading(j);
  }
  for (const std::string& e : creep_events) event(e);
  // 2. Goals out, then torque on once each servo's goal reads back as its present position: a
  // SYNC_WRITE has no reply, and a lost one would leave an old goal to jump to. A servo whose torque
  // a fault turned off stays off (an activation after a reopened port must not revive it).
  auto faulted = [](const Joint& j) { return is_fault(j.off_reason); };
  for (Joint& j : joints_) j.torque_on = !faulted(j);  // so write_goals includes them
  if (write_goals(false) != TxResult::Ok) {
    message = "cannot write the first goals";
    return StartResult::BusError;
  }
  for (Joint& j : joints_) {
    j.torque_on = false;
    if (faulted(j)) continue;
    if (!goal_confirmed(j)) {
      message = who(j.cfg) + ": its goal position does not read back as its present position: torque stays off";
      return StartResult::BusError;
    }
    if (!torque_on(j)) {
      message = who(j.cfg) + ": cannot enable its torque";
      return StartResult::NoReply;
    }
  }
  active_ = true;
  accepting_ = true;
  message = "ok";
  return StartResult::Ok;
}

TargetResult Driver::set_targets(const TargetCommand& cmd, Clock::time_point now) {
  auto reject = [this](TargetResult r) {
    std::lock_guard lock(mutex_);
    ++targets_rejected_;
    return r;
  };
  if (!accepting_) return reject(TargetResult::NotActive);
  const size_t n = cmd.names.size();
  if (n == 0 || cmd.position_rad.size() != n || (!cmd.velocity_rad_s.empty() && cmd.velocity_rad_s.size() != n) ||
      (!cmd.torque_limit_ratio.empty() && cmd.torque_limit_ratio.size() != n))
    return reject(TargetResult::RejectedSizes);
  auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  if (!finite(cmd.position_rad) || !finite(cmd.velocity_rad_s) || !finite(cmd.torque_limit_ratio))
    return reject(TargetResult::RejectedNotFinite);
  auto negative = [](const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return x < 0; });
  };
  if (negative(cmd.velocity_rad_s) || negative(cmd.torque_limit_ratio)) return reject(TargetResult::RejectedNegative);

  std::vector<std::pair<size_t, Goal>> goals;
  bool clamped = false;
  for (size_t i = 0; i < n; ++i) {
    size_t index = joints_.size();
    for (size_t k = 0; k < joints_.size(); ++k)
      if (joints_[k].cfg.joint == cmd.names[i]) index = k;
    if (index == joints_.size()) return reject(TargetResult::RejectedUnknownJoint);
    const Joint& j = joints_[index];  // only immutable fields (config, limits, ticks) are read here
    const double p = cmd.position_rad[i];
    if (p < j.limits.min_rad || p > j.limits.max_rad) clamped = true;
    double v = cmd.velocity_rad_s.empty() ? j.limits.max_velocity_rad_s : cmd.velocity_rad_s[i];
    if (v > j.limits.max_velocity_rad_s) {
      v = j.limits.max_velocity_rad_s;
      clamped = true;
    }
    double t = cmd.torque_limit_ratio.empty() ? j.cfg.torque_limit_ratio : cmd.torque_limit_ratio[i];
    if (t > j.cfg.torque_limit_ratio) {
      t = j.cfg.torque_limit_ratio;
      clamped = true;
    }
    Goal g;
    g.position_ticks = joint_to_ticks(j, p);
    g.speed_units = j.cfg.model->moving_speed_units(v);
    g.torque_units = ServoModel::torque_units(t, j.torque_full_scale);
    goals.emplace_back(index, g);
  }
  {
    std::lock_guard lock(mutex_);
    // Stale: derived from a frame older than the watchdog timeout, in the stream's time or (when
    // known and enabled) in wall time since its publication.
    const auto max_age = to_duration(options_.watchdog_timeout_s);
    const int64_t max_age_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(max_age).count();
    const auto newest = newest_stamp_ns_.find(cmd.frame_id);
    const bool stale_in_stream = newest != newest_stamp_ns_.end() && cmd.stamp_ns < newest->second - max_age_ns;
    if (newest == newest_stamp_ns_.end() || cmd.stamp_ns > newest->second) newest_stamp_ns_[cmd.frame_id] = cmd.stamp_ns;
    const bool stale_in_wall_time = options_.stale_by_publish_time && cmd.source_publish_time_ns > 0 &&
                                    wall_clock_ns_() - cmd.source_publish_time_ns > max_age_ns;
    if (last_accepted_.size() != joints_.size()) last_accepted_.assign(joints_.size(), std::nullopt);
    if (stale_in_stream || stale_in_wall_time) {
      // Only a resend of the goals the joints have, while their watchdog still holds them, passes:
      // it keeps them, it moves nothing.
      const bool keeps = std::all_of(goals.begin(), goals.end(), [&](const auto& ig) {
        const auto& last = last_accepted_[ig.first];
        return last && last->first == ig.second && now - last->second < max_age;
      });
      if (!keeps) {
        ++targets_rejected_;
        ++targets_stale_;
        return TargetResult::RejectedStale;
      }
    }
    // A frame counts once, with the first goals it changed: motion resends its latest targets at a
    // minimum rate, with the newest frame it derived them from, and a frame that changed no goal
    // (a resend, or an input that left the targets as they were) has no latency to the bus. Frames
    // are published in time order, so "new" is "newer than any frame counted for these joints" (a
    // window of recent frames counted a resend again once enough other frames had passed).
    if (newest_counted_frame_ns_.size() != joints_.size()) newest_counted_frame_ns_.assign(joints_.size(), INT64_MIN);
    bool new_frame = false;
    for (const auto& [index, g] : goals) {
      const auto& last = last_accepted_[index];
      const bool changes = !last || !(last->first == g);
      if (changes && cmd.source_publish_time_ns > newest_counted_frame_ns_[index]) {
        newest_counted_frame_ns_[index] = cmd.source_publish_time_ns;
        new_frame = true;
      }
    }
    for (const auto& [index, g] : goals) {
      pending_[index] = Pending{true, g};
      last_accepted_[index] = std::make_pair(g, now);
    }
    if (new_frame) pending_latency_.push_back(LatencySample{cmd.frame_seq, cmd.source_publish_time_ns, 0});
    ++targets_accepted_;
    if (clamped) ++targets_clamped_;
  }
  {
    std::lock_guard lock(new_targets_mutex_);  // so a waiter between its check and its wait hears it
    new_targets_ = true;
  }
  new_targets_cv_.notify_one();
  return clamped ? TargetResult::Clamped : TargetResult::Accepted;
}

bool Driver::wait_for_new_targets(std::chrono::steady_clock::time_point deadline) {
  std::unique_lock lock(new_targets_mutex_);
  return new_targets_cv_.wait_until(lock, deadline, [this] { return new_targets_.load(); });
}

CycleResult Driver::write_new_targets(Clock::time_point now) {
  bool carried = false;
  apply_pending(now, carried);
  if (carried && write_goals(true) == TxResult::IoError) return CycleResult::IoError;
  return CycleResult::Ok;
}

void Driver::apply_pending(Clock::time_point now, bool& carried_new_target) {
  carried_new_target = false;
  if (!new_targets_.exchange(false)) return;
  std::vector<Pending> pending;
  std::vector<LatencySample> samples;
  {
    std::lock_guard lock(mutex_);  // goals and their frames are taken together
    pending.swap(pending_);
    pending_.assign(joints_.size(), Pending{});
    samples.swap(pending_latency_);
  }
  for (size_t k = 0; k < joints_.size(); ++k) {
    if (!pending[k].valid) continue;
    Joint& j = joints_[k];
    j.last_target = now;
    j.targeted = true;
    if (!j.responding) continue;  // a vanished servo's joint is held
    if (is_fault(j.off_reason)) continue;
    j.goal = pending[k].goal;
    carried_new_target = true;
    if (j.watchdog_tripped) {
      j.watchdog_tripped = false;
      if (!j.torque_on) j.needs_torque_on = true;
      event(j.cfg.joint + ": targets again, watchdog cleared");
    }
  }
  if (carried_new_target) in_flight_latency_.insert(in_flight_latency_.end(), samples.begin(), samples.end());
}

TxResult Driver::write_goals(bool carried_new_target) {
  const ControlTableLayout& t = table();
  std::vector<SyncWriteEntry> entries;
  entries.reserve(joints_.size());
  for (Joint& j : joints_) {
    if (!j.torque_on && !j.needs_torque_on) continue;
    const Goal& g = j.goal;
    const uint16_t speed = j.creeping ? std::min(g.speed_units, j.creep_units) : g.speed_units;
    SyncWriteEntry e{j.cfg.id, std::vector<uint8_t>(t.goal_block.length, 0)};
    put_field(e.data, t.goal_block, t.goal_position, g.position_ticks);
    put_field(e.data, t.goal_block, t.moving_speed, speed);
    put_field(e.data, t.goal_block, t.torque_limit, g.torque_units);
    entries.push_back(std::move(e));
    j.reading.goal_ticks = g.position_ticks;
    j.reading.goal_rad = servo_to_joint_rad(j, g.position_ticks);
  }
  TxResult r = write_torque_limits();
  if (!entries.empty() && r != TxResult::IoError) {
    r = bus_.sync_write(t.goal_block.address, t.goal_block.length, entries);
    ++stats_.sync_writes;
  }
  if (carried_new_target) {
    std::vector<LatencySample> samples;
    samples.swap(in_flight_latency_);
    const int64_t now_ns = wall_clock_ns_ ? wall_clock_ns_() : 0;
    for (LatencySample& s : samples) {
      s.write_time_ns = now_ns;
      latency_.add(s);
      if (latency_cb_) latency_cb_(s);
    }
  }
  for (Joint& j : joints_) {
    if (j.needs_torque_on) {
      j.needs_torque_on = false;
      if (!torque_on(j)) event(j.cfg.joint + ": could not enable torque again");
    }
  }
  return r;
}

TxResult Driver::write_torque_limits() {
  const ControlTableLayout& t = table();
  if (t.goal_block.contains(t.torque_limit)) return TxResult::Ok;  // 1.0: it is in every goal write
  std::vector<SyncWriteEntry> entries;
  for (Joint& j : joints_) {
    if (!j.torque_on && !j.needs_torque_on) continue;
    if (j.torque_written == j.goal.torque_units) continue;
    SyncWriteEntry e{j.cfg.id, std::vector<uint8_t>(t.torque_limit.size, 0)};
    put_field(e.data, Block{t.torque_limit.address, t.torque_limit.size}, t.torque_limit, j.goal.torque_units);
    entries.push_back(std::move(e));
    j.torque_written = j.goal.torque_units;
  }
  if (entries.empty()) return TxResult::Ok;
  return bus_.sync_write(t.torque_limit.address, t.torque_limit.size, entries);
}

bool Driver::goal_confirmed(Joint& j) {
  const Register goal = table().goal_position;
  Reply reply;
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (bus_.read(j.cfg.id, goal.address, goal.size, reply) == TxResult::Ok && reply.params.size() == goal.size &&
        field(reply.params.data(), Block{goal.address, goal.size}, goal) == j.goal.position_ticks)
      return true;
    // Not there (the SYNC_WRITE was lost or corrupted on the line): write it to this servo alone.
    (void)bus_.write_register(j.cfg.id, goal, j.goal.position_ticks, reply);
  }
  return false;
}

bool Driver::torque_on(Joint& j) {
  Reply reply;
  for (int attempt = 0; attempt < 3; ++attempt) {
    // 2.0: a servo with a latched hardware error answers "result fail" and keeps its torque off.
    if (bus_.write_byte(j.cfg.id, table().torque_enable.address, 1, reply) == TxResult::Ok && !refused(reply)) {
      j.torque_on = true;
      j.off_reason = TorqueOffReason::None;
      return true;
    }
  }
  return false;
}

void Driver::torque_off(Joint& j, TorqueOffReason why) {
  Reply reply;
  bool ok = false;
  for (int attempt = 0; attempt < 3 && !ok; ++attempt)
    ok = bus_.write_byte(j.cfg.id, table().torque_enable.address, 0, reply) == TxResult::Ok;
  j.torque_on = false;
  j.needs_torque_on = false;
  j.off_reason = why;
  if (!ok) event(who(j.cfg) + ": torque off not confirmed");
}

void Driver::check_watchdog(Clock::time_point now) {
  const bool off = options_.watchdog_action == WatchdogAction::TorqueOff;
  const std::string action = off ? "torque off" : "holding";
  std::string never_targeted;  // one line for them: at start-up every joint waits for its first target
  for (Joint& j : joints_) {
    if (j.watchdog_tripped || !j.torque_on || !j.responding) continue;
    if (now - j.last_target < to_duration(options_.watchdog_timeout_s)) continue;
    j.watchdog_tripped = true;
    ++stats_.watchdog_trips;
    if (off) {
      torque_off(j, TorqueOffReason::Watchdog);
    } else {
      // Hold: stop where it is rather than finishing a move nobody commands any more.
      if (j.reading.have_state) j.goal.position_ticks = joint_to_ticks(j, j.reading.position_rad);
    }
    if (j.targeted)
      event(j.cfg.joint + ": no target for " + fixed(options_.watchdog_timeout_s, 2) + " s, " + action);
    else
      never_targeted += (never_targeted.empty() ? "" : " ") + j.cfg.joint;
  }
  if (!never_targeted.empty())
    event("no target yet " + fixed(options_.watchdog_timeout_s, 2) + " s after start-up, " + action + ": " + never_targeted);
}

bool Driver::answers_with_wide_margin(Joint& j) {
  const WideMargin wide(bus_, options_.startup_margin_s);
  Reply reply;
  // Twice: the late reply to the last READ may arrive during the first PING and spoil it.
  for (int attempt = 0; attempt < 2; ++attempt)
    if (bus_.ping(j.cfg.id, reply) == TxResult::Ok) return true;
  return false;
}

TxResult Driver::read_state(Joint& j) {
  const Block b = table().state_block;
  Reply reply;
  const TxResult r = bus_.read(j.cfg.id, b.address, b.length, reply);
  take_state(j, r, reply);
  return r;
}

TxResult Driver::read_states(const std::vector<Joint*>& due) {
  if (due.empty()) return TxResult::Ok;
  const Block b = table().state_block;
  std::vector<uint8_t> ids;
  ids.reserve(due.size());
  for (const Joint* j : due) ids.push_back(j->cfg.id);
  std::vector<SyncReadReply> replies;
  const TxResult r = bus_.sync_read(b.address, b.length, ids, replies);
  ++stats_.sync_reads;
  if (r != TxResult::Ok) {
    for (Joint* j : due) refresh_reading(*j);
    return r;
  }
  for (size_t k = 0; k < due.size(); ++k) take_state(*due[k], replies[k].result, replies[k].reply);
  return TxResult::Ok;
}

void Driver::take_state(Joint& j, TxResult r, const Reply& reply) {
  if (r == TxResult::Timeout) {
    ++j.consecutive_timeouts;
    if (j.responding && j.consecutive_timeouts >= options_.vanish_after_timeouts && answers_with_wide_margin(j)) {
      // Timeouts in a row, yet it answers a PING given the start-up margin: on a loaded host the
      // reply (or our wake-up) was late, the servo is there. Scheduling delay is not a vanish.
      ++stats_.late_answers;
      j.consecutive_timeouts = 0;
    }
    if (j.responding && j.consecutive_timeouts >= options_.vanish_after_timeouts) {
      j.responding = false;
      j.probe_countdown = options_.vanished_probe_period;
      ++stats_.vanish_events;
      event(who(j.cfg) + " stopped answering (" + std::to_string(j.consecutive_timeouts) +
            " timeouts in a row): its joint is held, the others go on");
    }
  }
  if (r != TxResult::Ok) {
    refresh_reading(j);
    return;
  }
  j.consecutive_timeouts = 0;
  if (!j.responding) {
    j.responding = true;
    event(who(j.cfg) + " answers again");
  }
  const ControlTableLayout& t = table();
  const ServoModel& m = *j.cfg.model;
  const uint8_t* d = reply.params.data();
  const Block b = t.state_block;
  const uint32_t raw_position = field(d, b, t.present_position);
  const int32_t ticks = t.protocol == Protocol::V2 ? sign_extend(raw_position, t.present_position.size)
                                                   : static_cast<int32_t>(raw_position);
  j.reading.have_state = true;
  j.reading.position_rad = servo_to_joint_rad(j, ticks);
  j.reading.velocity_rad_s = j.cfg.direction * m.present_speed_rad_s(field(d, b, t.present_speed));
  j.reading.load_ratio = j.cfg.direction * m.present_load_ratio(field(d, b, t.present_load));
  j.reading.voltage_v = ServoModel::voltage_v(field(d, b, t.present_voltage));
  j.reading.temperature_c = ServoModel::temperature_c(field(d, b, t.present_temperature));
  j.reading.error_bits = reply.error;
  if (j.creeping) {
    const double tol = m.rad_per_tick();
    if (j.reading.position_rad >= j.limits.min_rad - tol && j.reading.position_rad <= j.limits.max_rad + tol) {
      j.creeping = false;
      event(j.cfg.joint + " is inside its limits: the creep is over, targets move it at their own speed");
    }
  }
  if (t.protocol == Protocol::V2) {
    if (p2::alert(reply.error)) {
      check_hardware_error(j);
    } else {
      j.hardware_error_read = false;
      j.reading.hardware_error = 0;
    }
  } else if (needs_torque_off(reply.error) && (j.torque_on || j.off_reason == TorqueOffReason::None)) {
    const TorqueOffReason why =
        has(reply.error, ErrorBit::Overheating) ? TorqueOffReason::Overheating : TorqueOffReason::Overload;
    torque_off(j, why);
    ++stats_.faults_torque_off;
    event(who(j.cfg) + " reports " + describe_error_bits(reply.error) + " at " +
          std::to_string(j.reading.temperature_c) + " C: torque off");
  }
  refresh_reading(j);
}

void Driver::check_hardware_error(Joint& j) {
  // Once per alert while the torque is off already: the error stays until the servo is rebooted.
  if (j.hardware_error_read && !j.torque_on) return;
  Reply reply;
  const Register hes = table().hardware_error_status;
  if (bus_.read(j.cfg.id, hes.address, hes.size, reply) != TxResult::Ok || reply.params.size() != 1) return;
  j.hardware_error_read = true;
  const uint8_t bits = reply.params[0];
  const bool news = bits != j.reading.hardware_error;
  j.reading.hardware_error = bits;
  if (p2::needs_torque_off(bits) && (j.torque_on || j.off_reason == TorqueOffReason::None)) {
    torque_off(j, reason_for(bits));
    ++stats_.faults_torque_off;
    event(who(j.cfg) + " reports " + p2::describe_hardware_error(bits) + " at " + std::to_string(j.reading.temperature_c) +
          " C (Hardware Error Status " + hex(bits) + "): torque off");
  } else if (news && bits != 0) {
    event(who(j.cfg) + " reports " + p2::describe_hardware_error(bits) + " (Hardware Error Status " + hex(bits) + ")");
  }
}

void Driver::refresh_reading(Joint& j) {
  j.reading.torque_enabled = j.torque_on;
  j.reading.torque_off_reason = j.torque_on ? TorqueOffReason::None : j.off_reason;
  j.reading.responding = j.responding;
  j.reading.creeping = j.creeping;
  j.reading.counters = bus_.counters(j.cfg.id);
}

CycleResult Driver::cycle(Clock::time_point now) {
  const auto start = bus_.clock().now();
  bool carried = false;
  apply_pending(now, carried);
  check_watchdog(now);
  if (write_goals(carried) == TxResult::IoError) return CycleResult::IoError;

  const size_t reads = options_.reads_per_cycle == 0 ? joints_.size() : std::min(options_.reads_per_cycle, joints_.size());
  const bool sync = bus_.protocol() == Protocol::V2;
  std::vector<Joint*> due;
  bool degraded = false;
  for (size_t k = 0; k < reads; ++k) {
    // A target that arrived meanwhile takes the next free slot of the bus.
    if (!sync && new_targets_.load()) {
      apply_pending(bus_.clock().now(), carried);
      if (carried && write_goals(true) == TxResult::IoError) return CycleResult::IoError;
    }
    Joint& j = joints_[next_read_];
    next_read_ = (next_read_ + 1) % joints_.size();
    if (!j.responding) {
      degraded = true;
      if (--j.probe_countdown > 0) {
        refresh_reading(j);
        continue;
      }
      j.probe_countdown = options_.vanished_probe_period;
    }
    if (sync) {
      due.push_back(&j);  // one SYNC_READ for all, below
      continue;
    }
    if (read_state(j) == TxResult::IoError) return CycleResult::IoError;
  }
  if (sync) {
    // 2.0: a target that arrived during the SYNC_WRITE goes out before the SYNC_READ.
    if (new_targets_.load()) {
      apply_pending(bus_.clock().now(), carried);
      if (carried && write_goals(true) == TxResult::IoError) return CycleResult::IoError;
    }
    if (read_states(due) == TxResult::IoError) return CycleResult::IoError;
  }
  for (const Joint& j : joints_) degraded = degraded || !j.responding || is_fault(j.off_reason);
  ++stats_.cycles;
  stats_.last_cycle_s = std::chrono::duration<double>(bus_.clock().now() - start).count();
  return degraded ? CycleResult::Degraded : CycleResult::Ok;
}

bool Driver::park(Clock::time_point now) {
  accepting_ = false;
  for (Joint& j : joints_) {
    if (!j.torque_on || !j.responding) continue;
    j.goal.position_ticks = joint_to_ticks(j, j.limits.home_rad);
    j.goal.speed_units = j.cfg.model->moving_speed_units(j.limits.max_velocity_rad_s);
  }
  const auto deadline = now + to_duration(options_.park_timeout_s);
  while (bus_.clock().now() < deadline) {
    if (write_goals(false) == TxResult::IoError) return false;
    bool all_there = true;
    for (Joint& j : joints_) {
      if (!j.torque_on || !j.responding) continue;
      if (read_state(j) != TxResult::Ok) {
        all_there = false;
        continue;
      }
      const double goal_rad = servo_to_joint_rad(j, j.goal.position_ticks);
      all_there = all_there && std::fabs(j.reading.position_rad - goal_rad) <= options_.park_tolerance_rad;
    }
    if (all_there) return true;
    bus_.clock().sleep_until(bus_.clock().now() + std::chrono::milliseconds(10));
  }
  return false;
}

size_t Driver::deactivate() {
  const WideMargin wide(bus_, options_.startup_margin_s);
  accepting_ = false;
  active_ = false;
  size_t confirmed = 0;
  for (Joint& j : joints_) {
    Reply reply;
    bool ok = false;
    for (int attempt = 0; attempt < 3 && !ok; ++attempt) {
      if (bus_.write_byte(j.cfg.id, table().torque_enable.address, 0, reply) != TxResult::Ok) continue;
      // Confirm by reading it back (works whatever the status return level, if >= 1).
      ok = bus_.read(j.cfg.id, table().torque_enable.address, 1, reply) == TxResult::Ok && reply.params[0] == 0;
    }
    if (ok) ++confirmed;
    j.torque_on = false;
    j.off_reason = TorqueOffReason::Shutdown;
    refresh_reading(j);
  }
  // Belt and braces: one broadcast for any servo that did not confirm.
  const uint8_t zero[] = {0};
  (void)bus_.broadcast_write(table().torque_enable.address, zero);
  return confirmed;
}

std::vector<JointReading> Driver::readings() const {
  std::vector<JointReading> out;
  out.reserve(joints_.size());
  for (const Joint& j : joints_) out.push_back(j.reading);
  return out;
}

}  // namespace conbe::hw
