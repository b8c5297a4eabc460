#pragma once
// The bus component's logic, in the shape of a ros2_control SystemInterface (style.md), for either
// protocol (the bus's; each servo's model must speak it):
//   configure()  ping every id, check its model number, read its status return level and angle
//                (position) limits, set its return delay; on Protocol 2.0 also its operating mode
//                (position or extended position) and its hardware error status (refused, by bit);
//   activate()   torque on softly: the first goal is the present position (a servo outside its
//                joint's limits is refused, or brought in at the creep speed), and the torque goes on
//                only once the goal read back equals it;
//   cycle()      SYNC_WRITE the clamped goals, then the present states: 1.0 a READ per servo
//                round-robin (a target that arrives meanwhile goes out in the next free slot, before
//                the next READ), 2.0 one SYNC_READ of every servo due; watchdog, faults;
//   deactivate() torque off every servo (after an optional park).
// Time comes in as arguments and through the bus's BusClock (steady in production, simulated in
// tests: the park loop's waits and the cycle's own timing), plus a wall-clock function for latency
// stamps, so tests drive it all; set_targets() may be called from another thread than cycle().
//
// Safety, in order: a target with a NaN/inf is refused whole; every position is clamped to the
// intersection of joints.yaml, the bus config's own limits and the servo's angle-limit registers,
// then to 0..1023 ticks; speeds to the joint's maximum; torque ratios to the servo's ceiling.
// Overheating/overload (2.0: the alert bit, then Hardware Error Status read: overheating, overload,
// electrical shock, encoder or hall sensor) -> that servo's torque off (it stays off).
// Checksum/instruction errors -> the bus retries a bounded number of times. Timeouts are counted; after `vanish_after_timeouts` in a
// row a servo is reported gone, its joint held (its goal frozen) while the rest go on, and it is
// probed only every `vanished_probe_period` cycles until it answers again.

#include "conbe/hw_dynamixel/bus.hpp"
#include "conbe/hw_dynamixel/bus_config.hpp"
#include "conbe/hw_dynamixel/latency_stats.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace conbe::hw {

enum class WatchdogAction : uint8_t { Hold, TorqueOff };
enum class ShutdownAction : uint8_t { TorqueOff, ParkThenTorqueOff };
/// A servo found outside its joint's limits at start-up: refuse to start, or bring it in slowly.
enum class StartOutsideLimits : uint8_t { Refuse, Creep };

struct DriverOptions {
  std::optional<double> return_delay_s = 0.0;  // written at configure(); nullopt keeps the servo's
  double watchdog_timeout_s = 1.0;             // no target for a joint this long -> watchdog_action
  WatchdogAction watchdog_action = WatchdogAction::Hold;
  int vanish_after_timeouts = 5;
  int vanished_probe_period = 20;   // cycles between two READs of a vanished servo
  size_t reads_per_cycle = 0;       // 0: every servo each cycle
  int ping_attempts = 3;            // also every READ of the start-up (a lost reply must not fail it)
  double startup_margin_s = 0.05;   // reply-deadline margin during configure/activate/deactivate
  // Start-up never jumps (issue 16, item 3): a servo whose present position is outside its joint's
  // effective limits (by more than one tick) is refused, or with Creep its goal is the nearest limit
  // and every goal it gets is capped at creep_speed_rad_s until it is inside.
  StartOutsideLimits start_outside_limits = StartOutsideLimits::Refuse;
  double creep_speed_rad_s = 0.1;
  double park_tolerance_rad = 0.05;
  double park_timeout_s = 5.0;
  // Stale targets (issue 13): a target derived from a frame older than watchdog_timeout_s moves no
  // joint. Older in the stream's time: its stamp is that much behind the newest stamp of the same
  // camera (frame_id) seen in any target (works at any replay speed, no clock). Older in wall time
  // (when this is set): its frame was published (source_publish_time_ns) that long ago; needs the
  // camera's host clock in step with this one (NTP), hence the switch.
  bool stale_by_publish_time = true;
};

/// A target for a set of joints, as it came from one JointTargets message.
struct TargetCommand {
  std::vector<std::string> names;
  std::vector<double> position_rad;
  std::vector<double> velocity_rad_s;      // empty: each joint's maximum; 0: the slowest speed
  std::vector<double> torque_limit_ratio;  // empty: each servo's ceiling
  uint64_t frame_seq = 0;
  int64_t source_publish_time_ns = 0;  // 0: unknown (the wall-clock age is not checked)
  std::string frame_id;                // the camera of the frame (FrameRef header.frame_id)
  int64_t stamp_ns = 0;                // the frame's stamp (camera clock or dataset time)
};

enum class TargetResult : uint8_t {
  Accepted,
  Clamped,          // accepted, at least one value was clamped to a limit
  RejectedNotFinite,
  RejectedUnknownJoint,
  RejectedSizes,    // names/positions/velocities/torques of different lengths, or empty
  RejectedNegative, // a negative speed or torque ratio
  NotActive,        // before activate() or after deactivate()
  RejectedStale,    // derived from a frame older than the watchdog timeout (DriverOptions), and it
                    // would set a new goal (a resend of the goals the joints hold only keeps them)
};
[[nodiscard]] const char* to_string(TargetResult r);
[[nodiscard]] constexpr bool accepted(TargetResult r) {
  return r == TargetResult::Accepted || r == TargetResult::Clamped;
}

enum class StartResult : uint8_t { Ok, NoReply, WrongModel, BadLimits, BusError, OutsideLimits, WrongMode, HardwareError };
[[nodiscard]] const char* to_string(StartResult r);

enum class CycleResult : uint8_t { Ok, Degraded /* a servo vanished or faulted */, IoError };

/// Why a servo's torque is off.
enum class TorqueOffReason : uint8_t {
  None, NotActive, Watchdog, Overheating, Overload, Shutdown,
  ElectricalShock,  // 2.0 hardware error status bit 4
  HardwareError,    // 2.0: motor encoder or hall sensor
};
[[nodiscard]] const char* to_string(TorqueOffReason r);
/// The servo turned itself off, or had to be: its torque stays off (no target, no reopen revives it).
[[nodiscard]] constexpr bool is_fault(TorqueOffReason r) {
  return r == TorqueOffReason::Overheating || r == TorqueOffReason::Overload || r == TorqueOffReason::ElectricalShock ||
         r == TorqueOffReason::HardwareError;
}

/// What the driver knows of one joint (SI, joint space).
struct JointReading {
  std::string name;
  uint8_t id = 0;
  uint16_t model_number = 0;
  bool have_state = false;     // at least one READ succeeded
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
  double load_ratio = 0.0;
  double voltage_v = 0.0;
  double temperature_c = 0.0;
  uint8_t error_bits = 0;       // the last status error byte (1.0 error bits; 2.0 error number | alert)
  uint8_t hardware_error = 0;   // 2.0: Hardware Error Status (70), read when the alert bit is set
  bool torque_enabled = false;
  bool creeping = false;       // started outside its limits, coming in at the creep speed
  TorqueOffReason torque_off_reason = TorqueOffReason::NotActive;
  bool responding = true;
  double goal_rad = 0.0;       // what the bus was last told (after clamping)
  uint16_t goal_ticks = 0;
  double min_rad = 0.0, max_rad = 0.0;  // effective limits
  ServoCounters counters;
};

struct DriverStats {
  uint64_t cycles = 0;
  uint64_t sync_writes = 0;
  uint64_t targets_accepted = 0;
  uint64_t targets_rejected = 0;
  uint64_t targets_clamped = 0;
  uint64_t targets_stale = 0;  // of targets_rejected: derived from a frame older than the watchdog timeout
  uint64_t watchdog_trips = 0;
  uint64_t faults_torque_off = 0;
  uint64_t vanish_events = 0;
  uint64_t late_answers = 0;   // timeouts in a row, but a PING with the start-up margin was answered
  uint64_t sync_reads = 0;     // 2.0: SYNC_READs of the present states
  double last_cycle_s = 0.0;
};

class Driver {
 public:
  Driver(Bus& bus, std::vector<ServoConfig> servos, std::map<std::string, JointLimits> limits,
         DriverOptions options, std::function<int64_t()> wall_clock_ns);

  /// Start-up checks. On failure, `message` says which servo and why (tests match it).
  [[nodiscard]] StartResult configure(std::string& message);
  /// Goal := present position, then torque on. `now` starts every joint's watchdog.
  [[nodiscard]] StartResult activate(Clock::time_point now, std::string& message);
  /// Thread-safe. Validates and clamps, then queues for the next free bus slot.
  [[nodiscard]] TargetResult set_targets(const TargetCommand& cmd, Clock::time_point now);
  /// One cycle (1 SYNC_WRITE + the READs), at the caller's fixed rate.
  [[nodiscard]] CycleResult cycle(Clock::time_point now);
  /// Between cycles: the targets set_targets() took since the cycle go to the bus at once (one
  /// SYNC_WRITE) instead of at the next cycle, which cost a frame about half a period. Ok (and no
  /// write) when none are pending.
  [[nodiscard]] CycleResult write_new_targets(Clock::time_point now);
  /// The bus thread's wait between cycles: until set_targets() took new targets (true) or the
  /// steady clock reaches `deadline` (false).
  [[nodiscard]] bool wait_for_new_targets(std::chrono::steady_clock::time_point deadline);
  /// Moves every responding joint to its home (joints.yaml home_rad) and waits (bounded).
  [[nodiscard]] bool park(Clock::time_point now);
  /// Torque off every servo; returns how many confirmed it (a READ of the register, or the write's
  /// status). Called at shutdown.
  [[nodiscard]] size_t deactivate();

  [[nodiscard]] std::vector<JointReading> readings() const;
  [[nodiscard]] DriverStats stats() const;
  [[nodiscard]] const LatencyStats& latency() const { return latency_; }
  /// Things worth a log line (vanished, faults, watchdog), oldest first; drained by the caller.
  [[nodiscard]] std::vector<std::string> take_events();
  /// Called (on the cycle's thread) for every goal write that carried a new target.
  void on_latency_sample(std::function<void(const LatencySample&)> callback) { latency_cb_ = std::move(callback); }
  [[nodiscard]] size_t joint_count() const { return joints_.size(); }

 private:
  struct Goal {
    uint16_t position_ticks = 512;
    uint16_t speed_units = 1;
    uint16_t torque_units = 1023;
    bool operator==(const Goal&) const = default;
  };
  struct Joint {
    ServoConfig cfg;
    JointLimits limits;      // effective, joint space
    uint16_t min_ticks = 0, max_ticks = 1023;
    Goal goal;
    bool torque_on = false;
    TorqueOffReason off_reason = TorqueOffReason::NotActive;
    bool needs_torque_on = false;
    bool responding = true;
    int consecutive_timeouts = 0;
    int probe_countdown = 0;
    Clock::time_point last_target{};
    bool targeted = false;  // a target came since start-up (the watchdog says so when it trips)
    bool watchdog_tripped = false;
    bool creeping = false;        // outside its limits since start-up: goals at most creep_units fast
    uint16_t creep_units = 1;
    std::optional<uint16_t> torque_written;  // 2.0: the goal PWM the servo has (outside the goal block)
    uint16_t torque_full_scale = 1023;       // a torque ratio of 1: 1.0 1023; 2.0 its PWM limit (36), read

    bool hardware_error_read = false;        // 2.0: Hardware Error Status read since the alert came
    JointReading reading;
  };
  struct Pending {
    bool valid = false;
    Goal goal;
  };

  [[nodiscard]] double servo_to_joint_rad(const Joint& j, int32_t ticks) const;
  [[nodiscard]] const ControlTableLayout& table() const { return layout_for(bus_.protocol()); }
  [[nodiscard]] uint16_t joint_to_ticks(const Joint& j, double joint_rad) const;
  void apply_pending(Clock::time_point now, bool& carried_new_target);
  [[nodiscard]] TxResult write_goals(bool carried_new_target);
  void check_watchdog(Clock::time_point now);
  [[nodiscard]] TxResult read_state(Joint& j);
  /// What a READ (or this servo's part of a SYNC_READ) of the state block said.
  void take_state(Joint& j, TxResult r, const Reply& reply);
  /// 2.0: one SYNC_READ of the state block for `due`.
  [[nodiscard]] TxResult read_states(const std::vector<Joint*>& due);
  /// 2.0: the alert bit was set: read Hardware Error Status and act on it.
  void check_hardware_error(Joint& j);
  /// Reads the goal back until it is `j.goal`'s position (rewriting it if not), a few times.
  [[nodiscard]] bool goal_confirmed(Joint& j);
  /// 2.0: the goal PWM of the joints whose torque ratio changed (it is outside the goal block).
  [[nodiscard]] TxResult write_torque_limits();
  [[nodiscard]] StartResult configure_joint(Joint& j, std::string& message);
  /// A READ during start-up, tried ping_attempts times on a timeout, a corrupt reply or a refusal.
  [[nodiscard]] TxResult startup_read(uint8_t id, uint16_t address, uint16_t length, Reply& reply);
  /// 2.0: the status says the instruction was not carried out (an error number).
  [[nodiscard]] bool refused(const Reply& reply) const;
  [[nodiscard]] bool answers_with_wide_margin(Joint& j);
  void torque_off(Joint& j, TorqueOffReason why);
  [[nodiscard]] bool torque_on(Joint& j);
  void event(const std::string& text);
  [[nodiscard]] Joint* find_joint(const std::string& name);
  void refresh_reading(Joint& j);
  /// Widens the bus's reply margin for the lifetime of the guard.
  class WideMargin {
   public:
    WideMargin(Bus& bus, double margin_s) : bus_(bus), saved_(bus.options().timeout_margin_s) {
      bus_.set_timeout_margin_s(std::max(saved_, margin_s));
    }
    ~WideMargin() { bus_.set_timeout_margin_s(saved_); }
    WideMargin(const WideMargin&) = delete;
    WideMargin& operator=(const WideMargin&) = delete;

   private:
    Bus& bus_;
    double saved_;
  };

  Bus& bus_;
  std::vector<Joint> joints_;
  DriverOptions options_;
  std::function<int64_t()> wall_clock_ns_;
  std::function<void(const LatencySample&)> latency_cb_;
  bool active_ = false;
  size_t next_read_ = 0;

  mutable std::mutex mutex_;  // guards pending_, pending_latency_, events_, target counters
  std::vector<Pending> pending_;
  std::vector<LatencySample> pending_latency_;
  // Per joint, the source_publish_time_ns of the newest frame counted: a frame counts once, however
  // often (and after however many other frames) motion resends targets derived from it.
  std::vector<int64_t> newest_counted_frame_ns_;
  // Stale targets: the newest frame stamp per camera (frame_id) seen in a target, and per joint the
  // last goal accepted and when (a stale resend of it keeps the joint going until its watchdog).
  std::map<std::string, int64_t> newest_stamp_ns_;
  std::vector<std::optional<std::pair<Goal, Clock::time_point>>> last_accepted_;
  std::vector<std::string> events_;
  std::vector<LatencySample> in_flight_latency_;  // cycle thread: frames whose goals go out next
  std::atomic<bool> new_targets_{false};
  std::mutex new_targets_mutex_;  // with new_targets_cv_: wakes wait_for_new_targets()
  std::condition_variable new_targets_cv_;
  std::atomic<bool> accepting_{false};

  DriverStats stats_;  // cycle-thread counters; the target counters live under mutex_
  uint64_t targets_accepted_ = 0, targets_rejected_ = 0, targets_clamped_ = 0, targets_stale_ = 0;
  LatencyStats latency_;
};

}  // namespace conbe::hw
