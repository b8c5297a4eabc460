// conbe-hw-dynamixel: the only process that opens the Dynamixel bus (design.md §6, thesis §3.1).
//
// Subscribes joint_targets/arm and joint_targets/head (Qos::Command), taking them only from writers
// of target_participants (motion) and at most max_targets_per_s from each (target_gate.hpp; what it
// refuses is counted in diagnostics and the exit summary, and logged rate-limited); publishes joint_states
// (sensor_msgs/JointState layout, Qos::State: a latest-value stream, so a late joiner gets the
// current pose at once and a slow reader drops stale states instead of queueing them),
// servo_states (conbe_msgs/ServoStates, Qos::State) and diagnostics (1 Hz, from the runtime).
//
// Threads: the bus cycle runs on its own thread at a fixed rate (steady clock); the runtime's spin
// thread takes targets (Driver::set_targets is thread-safe) and publishes the latest snapshot of the
// cycle from a timer, so nothing touches DDS after spin() returns. At SIGINT/SIGTERM spin() returns,
// the cycle stops, and the servos are parked (optional) and their torque turned off before exit.
#include "conbe/hw_dynamixel/bus.hpp"
#include "conbe/hw_dynamixel/bus_config.hpp"
#include "conbe/hw_dynamixel/driver.hpp"
#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/latency_timer.hpp"
#include "conbe/hw_dynamixel/serial_port.hpp"
#include "conbe/hw_dynamixel/status_error2.hpp"
#include "conbe/hw_dynamixel/target_gate.hpp"
#include "conbe/hw_dynamixel/wire_timing.hpp"
#include "conbe/runtime/declared_topics.hpp"
#include "conbe/runtime/node.hpp"
#include "conbe/runtime/throttled_log.hpp"
#include "conbe/runtime/time.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace {

namespace hw = conbe::hw;
namespace rt = conbe::rt;

rt::Parameters declare() {
  rt::Parameters p;
  p.text("port", std::string("/dev/ttyUSB0"), "serial device of the RS-485 adapter (or the simulator's pty link)");
  p.number("port_wait_s", 5.0, 0.0, 600.0, "s", "how long to wait for the port to appear (the simulator may start later)");
  p.integer("protocol", 1, 1, 2, "", "Dynamixel protocol of the bus: 1 (DX-117, RX-64) or 2 (X series); every servo's model must speak it");
  p.number("baud_bps", 1e6, 7343.0, 4.5e6, "bit/s", "bus speed; Tables 3.1/3.2: 7343 bps .. 1 Mbps; X series up to 4.5 Mbps");
  p.flag("set_latency_timer", true,
         "a USB serial adapter's latency timer above 1 ms is set to 1 ms when this process may (else a warning says how)");
  p.flag("echo", false, "the adapter echoes what it sends (half-duplex without echo cancel): discard it");
  p.number("cycle_rate_hz", 100.0, 1.0, 1000.0, "Hz", "fixed rate of the bus cycle (1 SYNC_WRITE + READs)");
  p.number("return_delay_us", 0.0, -1.0, 508.0, "us", "return delay written to every servo at start-up; -1 keeps theirs");
  p.number("timeout_margin_s", 0.003, 0.0, 1.0, "s", "margin over wire time + return delay for every reply deadline");
  p.integer("max_retries", 2, 0, 10, "", "retries of a corrupted reply or a checksum/instruction error");
  p.integer("vanish_after_timeouts", 5, 1, 1000, "", "timeouts in a row before a servo is reported gone");
  p.integer("vanished_probe_period", 20, 1, 10000, "cycles", "how often a vanished servo is probed");
  p.integer("reads_per_cycle", 0, 0, 253, "", "READs per cycle, round-robin; 0 = every servo");
  p.number("watchdog_timeout_s", 1.0, 0.01, 3600.0, "s", "no target for a joint this long -> watchdog_action");
  p.choice("watchdog_action", "hold", {"hold", "torque_off"}, "hold (stop where it is) or torque_off");
  p.flag("stale_by_publish_time", true,
         "also refuse a target whose frame was published (wall clock) more than watchdog_timeout_s ago; needs the "
         "camera host's clock in step (NTP). Stale in the stream's time (stamp behind the camera's newest) is always refused");
  p.choice("shutdown_action", "torque_off", {"torque_off", "park"}, "torque_off, or park (home_rad of joints.yaml) then torque_off");
  p.number("park_timeout_s", 5.0, 0.0, 60.0, "s", "longest park before torque off");
  p.integer("reopen_attempts", 3, 0, 100, "",
            "a serial port error (adapter unplugged): reopen the port and re-run the start-up this many times, then "
            "torque off what still answers and exit 1");
  p.number("reopen_wait_s", 1.0, 0.0, 60.0, "s", "wait before each reopen attempt");
  p.choice("start_outside_limits", "refuse", {"refuse", "creep"},
           "a servo outside its joint's limits at start-up: refuse to start (naming it), or creep it in at creep_speed_rad_s");
  p.number("creep_speed_rad_s", 0.1, 0.01, 1.0, "rad/s", "speed at which start_outside_limits: creep brings a joint into its limits");
  p.text("joint_limits_file", std::string(""), "joints.yaml (motion's limits, clamped to); relative to this file");
  p.text("latency_log", std::string(""), "CSV of (frame_seq, source_publish_time_ns, write_time_ns), one row per frame at its first goal write; empty: none");
  p.texts("target_participants", std::vector<std::string>{"motion"},
          "joint targets are taken only from writers of these participants (components); empty: from any writer. "
          "A name is what a participant announces: authenticated only with DDS Security on (docs/security.md)");
  p.number("max_targets_per_s", 500.0, 1.0, 1e6, "1/s",
           "per writer: more targets than this a second are refused (counted); the bus writes the newest once a cycle");
  p.number("target_burst", 50.0, 1.0, 1e6, "", "per writer: targets taken at once before max_targets_per_s applies");
  p.number("state_publish_rate_hz", 100.0, 1.0, 1000.0, "Hz", "joint_states rate (latest cycle's readings)");
  p.number("servo_states_rate_hz", 10.0, 0.1, 1000.0, "Hz", "servo_states rate");
  p.integer("rt_priority", 0, 0, 99, "", "SCHED_FIFO priority of the bus cycle thread (best effort); 0 = normal");
  p.section("servos", true, "the chain: [{joint, id, model, offset_rad, direction, min_rad, max_rad, ...}]");
  return p;
}

/// Everything that outlives the Node: the bus, the driver and the cycle thread.
struct Hardware {
  hw::SteadyBusClock clock;
  std::unique_ptr<hw::SerialPort> port;
  std::unique_ptr<hw::Bus> bus;
  std::unique_ptr<hw::Driver> driver;
  std::unique_ptr<hw::TargetGate> gate;  // used on the spin thread only (callbacks and timers)
  std::thread thread;
  std::atomic<bool> stop{false};
  std::atomic<bool> failed{false};
  hw::ShutdownAction shutdown_action = hw::ShutdownAction::TorqueOff;
  std::ofstream latency_csv;
  // Reopening a failed port (issue 16, item 4).
  std::string device;
  double baud_bps = 1e6;
  int reopen_attempts = 3;
  double reopen_wait_s = 1.0;

  // Leaving the servos safe (stop the cycle, park if configured, torque off) happens once, from the
  // runtime's stop hook as soon as spin() returns (before the DDS teardown), from the forced exit of
  // a stop that hangs, or from main when setup failed after activation.
  std::timed_mutex safe_mutex;
  bool safe_done = false;

  std::mutex mutex;  // guards the snapshot
  std::vector<hw::JointReading> readings;
  hw::DriverStats stats;
  hw::BusTotals totals;
  double latency_p50_s = 0, latency_p99_s = 0;
  uint64_t latency_count = 0;
  uint64_t snapshot_seq = 0;
  std::vector<std::string> events;
};

std::unique_ptr<hw::SerialPort> open_port(const std::string& device, double baud, double wait_s, const rt::Logger& log) {
  const auto deadline = std::chrono::steady_clock::now() + hw::to_duration(wait_s);
  for (bool logged = false;; logged = true) {
    if (std::filesystem::exists(device) || std::chrono::steady_clock::now() >= deadline)
      return std::make_unique<hw::SerialPort>(device, baud);  // throws with the reason
    if (!logged) log.info("waiting for ", device);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

/// The port failed (the adapter was unplugged, its driver reset): reopen it and run the start-up
/// again (ping, models, limits, present positions as goals, torque on), at most reopen_attempts
/// times. False when it did not come back (or a stop was asked for meanwhile).
bool reopen(Hardware& h, const rt::Logger& log) {
  std::string last_reason = "the port did not open";
  for (int attempt = 1; attempt <= h.reopen_attempts; ++attempt) {
    log.warn("the serial port ", h.device, " failed: reopening it, attempt ", attempt, " of ", h.reopen_attempts);
    const auto until = h.clock.now() + hw::to_duration(h.reopen_wait_s);
    while (!h.stop && h.clock.now() < until) h.clock.sleep_until(std::min(until, h.clock.now() + std::chrono::milliseconds(50)));
    if (h.stop) return false;
    std::unique_ptr<hw::SerialPort> port;
    try {
      port = std::make_unique<hw::SerialPort>(h.device, h.baud_bps);
    } catch (const std::exception& e) {
      log.warn(e.what());
      last_reason = std::string("the port did not open: ") + e.what();
      continue;
    }
    h.bus->set_transport(*port);
    h.port = std::move(port);
    std::string message;
    if (h.driver->configure(message) != hw::StartResult::Ok || h.driver->activate(h.clock.now(), message) != hw::StartResult::Ok) {
      log.warn("after reopening ", h.device, ": ", message);
      last_reason = "its start-up failed: " + message;
      continue;
    }
    log.info("bus back on ", h.device, " after ", attempt, " reopen attempt(s): start-up checks passed, torque on, "
             "holding the present positions");
    return true;
  }
  log.error("the serial port ", h.device, " did not come back after ", h.reopen_attempts,
            " attempt(s): torque off what still answers, then stopping (last attempt: ", last_reason, ")");
  return false;
}

void cycle_loop(Hardware& h, double rate_hz, int rt_priority, const rt::Logger& log) {
  // Reply deadlines are a few hundred microseconds: wake up on time (no timer slack; optionally a
  // real-time class, best effort: refused without CAP_SYS_NICE, which is fine).
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (rt_priority > 0) {
    sched_param sp{};
    sp.sched_priority = rt_priority;
    if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0)
      log.warn("SCHED_FIFO ", rt_priority, " refused for the bus thread: running without it");
  }
  const auto period = hw::to_duration(1.0 / rate_hz);
  auto next = std::chrono::steady_clock::now();
  while (!h.stop) {
    hw::CycleResult r = h.driver->cycle(std::chrono::steady_clock::now());
    {
      std::lock_guard lock(h.mutex);
      h.readings = h.driver->readings();
      h.stats = h.driver->stats();
      h.totals = h.bus->totals();
      h.latency_p50_s = h.driver->latency().quantile_s(0.5);
      h.latency_p99_s = h.driver->latency().quantile_s(0.99);
      h.latency_count = h.driver->latency().count();
      ++h.snapshot_seq;
      for (auto& e : h.driver->take_events()) h.events.push_back(std::move(e));
    }
    if (r != hw::CycleResult::IoError) {
      next += period;
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;  // overran: start the next cycle at once, never burst to catch up
      // Until then a target that arrives goes to the bus at once: waiting for the cycle cost each
      // frame about half a period (issue 18). At most kEarlyWritesPerGap (motion's arm and head
      // targets of a frame come together), so no stream of targets crowds the cycle's reads out.
      constexpr int kEarlyWritesPerGap = 2;
      for (int early = 0; early < kEarlyWritesPerGap && r != hw::CycleResult::IoError && !h.stop &&
                          h.driver->wait_for_new_targets(next);
           ++early)
        r = h.driver->write_new_targets(std::chrono::steady_clock::now());
    }
    if (r == hw::CycleResult::IoError) {
      if (!reopen(h, log)) {
        h.failed = true;
        return;
      }
      next = std::chrono::steady_clock::now();
      continue;
    }
    std::this_thread::sleep_until(next);
  }
}

/// Stops the cycle, parks (if configured) and turns every servo's torque off. Logs only afterwards:
/// the log may be a pipe whose reader is gone, and nothing here may wait for it.
void leave_safe(Hardware& h, const rt::Logger& log) {
  std::unique_lock lock(h.safe_mutex, std::defer_lock);
  // A second caller (the forced exit) waits for the first, which is bounded by park_timeout_s.
  if (!lock.try_lock_for(std::chrono::seconds(70)) || h.safe_done) return;
  h.safe_done = true;
  h.stop = true;
  if (h.thread.joinable()) h.thread.join();
  if (!h.driver) return;
  // After a port failure too: torque off whatever still answers (on a dead port every write fails
  // at once). No park then: the bus is not to be trusted with a move.
  std::optional<bool> parked;
  if (h.shutdown_action == hw::ShutdownAction::ParkThenTorqueOff && !h.failed)
    parked = h.driver->park(std::chrono::steady_clock::now());
  const size_t confirmed = h.driver->deactivate();
  if (parked) log.info(*parked ? "parked" : "park incomplete (timeout)");
  log.info("torque off: ", confirmed, " of ", h.driver->joint_count(), " servos confirmed");
}

/// What this component publishes and subscribes (conbe/runtime/interface.hpp): the runtime refuses
/// any other topic, --help lists them, conbe-launch checks a launch file's wiring with them.
conbe::rt::Interface declared_topics() {
  using conbe::rt::Qos;
  using namespace conbe_msgs::msg;
  return {conbe::rt::subscribes<JointTargets>("joint_targets/arm", Qos::Command, "the arm's targets (motion's only)"),
          conbe::rt::subscribes<JointTargets>("joint_targets/head", Qos::Command, "the head's targets (motion's only)"),
          conbe::rt::publishes<sensor_msgs::msg::JointState>("joint_states", Qos::State, "every joint's position and velocity"),
          conbe::rt::publishes<ServoStates>("servo_states", Qos::State, "every servo's registers")};
}

}  // namespace

int main(int argc, char** argv) {
  Hardware h;
  const rt::Logger log("hw_dynamixel");
  const int code = rt::run_component("hw_dynamixel", declare(), argc, argv, [&h, &log](rt::Node& node) {
    const rt::Parameters& p = node.params();
    // Config: the chain, the joint limits, the policies.
    const std::vector<hw::ServoConfig> servos = hw::parse_servos(p.get_section("servos"));
    const hw::Protocol protocol = p.get_int("protocol") == 2 ? hw::Protocol::V2 : hw::Protocol::V1;
    for (size_t k = 0; k < servos.size(); ++k)
      if (servos[k].model->protocol() != protocol)
        throw rt::ConfigError(p.file() + ": key 'servos[" + std::to_string(k) + "].model': " +
                              std::string(servos[k].model->name) + " speaks Protocol " +
                              std::to_string(hw::protocol_number(servos[k].model->protocol())) + ", but 'protocol' is " +
                              std::to_string(hw::protocol_number(protocol)));
    std::map<std::string, hw::JointLimits> limits;
    if (const std::string f = p.get_string("joint_limits_file"); !f.empty()) limits = hw::load_joint_limits(p.get_path("joint_limits_file"));
    for (const hw::ServoConfig& s : servos)
      if (!limits.empty() && !limits.count(s.joint))
        throw rt::ConfigError(p.file() + ": key 'servos': joint '" + s.joint + "' is not in " + p.get_string("joint_limits_file"));
    hw::DriverOptions o;
    const double rd = p.get_double("return_delay_us");
    o.return_delay_s = rd < 0 ? std::nullopt : std::optional<double>(rd * 1e-6);
    o.watchdog_timeout_s = p.get_double("watchdog_timeout_s");
    // Both actions are choices, checked at load.
    const std::string wa = p.get_string("watchdog_action");
    o.watchdog_action = wa == "hold" ? hw::WatchdogAction::Hold : hw::WatchdogAction::TorqueOff;
    const std::string sa = p.get_string("shutdown_action");
    h.shutdown_action = sa == "park" ? hw::ShutdownAction::ParkThenTorqueOff : hw::ShutdownAction::TorqueOff;
    o.vanish_after_timeouts = static_cast<int>(p.get_int("vanish_after_timeouts"));
    o.vanished_probe_period = static_cast<int>(p.get_int("vanished_probe_period"));
    o.reads_per_cycle = static_cast<size_t>(p.get_int("reads_per_cycle"));
    o.park_timeout_s = p.get_double("park_timeout_s");
    o.stale_by_publish_time = p.get_bool("stale_by_publish_time");
    o.start_outside_limits =
        p.get_string("start_outside_limits") == "creep" ? hw::StartOutsideLimits::Creep : hw::StartOutsideLimits::Refuse;
    o.creep_speed_rad_s = p.get_double("creep_speed_rad_s");

    // Bus: open, configure (ping, model, limits, return delay), activate (soft torque on).
    const std::string device = p.get_string("port");
    h.device = device;
    h.baud_bps = p.get_double("baud_bps");
    h.reopen_attempts = static_cast<int>(p.get_int("reopen_attempts"));
    h.reopen_wait_s = p.get_double("reopen_wait_s");
    h.port = open_port(device, p.get_double("baud_bps"), p.get_double("port_wait_s"), node.log());
    // A USB adapter's latency timer (16 ms by default) would dominate every reply.
    const hw::LatencyTimerCheck lt = hw::check_latency_timer(device, p.get_bool("set_latency_timer"));
    if (lt.state == hw::LatencyTimerCheck::State::TooHigh || lt.state == hw::LatencyTimerCheck::State::Unreadable)
      node.log().warn(lt.message);
    else if (lt.state != hw::LatencyTimerCheck::State::NotUsbSerial)
      node.log().info(lt.message);
    hw::BusOptions bo;
    bo.echo = p.get_bool("echo");
    bo.timeout_margin_s = p.get_double("timeout_margin_s");
    bo.max_retries = static_cast<int>(p.get_int("max_retries"));
    h.bus = std::make_unique<hw::Bus>(*h.port, bo, h.clock, protocol);
    h.driver = std::make_unique<hw::Driver>(*h.bus, servos, limits, o, [] { return rt::wall_clock_ns(); });
    node.on_stop([&h, &log] { leave_safe(h, log); });
    std::string message;
    if (const hw::StartResult r = h.driver->configure(message); r != hw::StartResult::Ok)
      throw std::runtime_error("start-up check failed on " + device + ": " + message);
    if (const hw::StartResult r = h.driver->activate(std::chrono::steady_clock::now(), message); r != hw::StartResult::Ok)
      throw std::runtime_error("activation failed on " + device + ": " + message);
    node.log().info("bus up on ", device, " at ", p.get_double("baud_bps"), " bps, Protocol ", hw::protocol_number(protocol), ": ", servos.size(),
                    " servos answer with the configured models; torque on, holding their present positions");

    if (const std::string f = p.get_string("latency_log"); !f.empty()) {
      h.latency_csv.open(p.get_path("latency_log"));
      if (!h.latency_csv) throw rt::ConfigError("latency_log: cannot write '" + f + "'");
      h.latency_csv << "frame_seq,source_publish_time_ns,write_time_ns\n";
      h.driver->on_latency_sample([&h](const hw::LatencySample& s) {
        h.latency_csv << s.frame_seq << ',' << s.source_publish_time_ns << ',' << s.write_time_ns << '\n';
        h.latency_csv.flush();  // readable while running (a line per target: cheap)
      });
    }

    // Targets: from the expected writers only, rate-limited per writer, then the driver's checks.
    hw::TargetGateOptions gate_options;
    const std::vector<std::string>& participants = p.get_strings("target_participants");
    gate_options.participants = {participants.begin(), participants.end()};
    gate_options.max_per_s = p.get_double("max_targets_per_s");
    gate_options.burst = p.get_double("target_burst");
    h.gate = std::make_unique<hw::TargetGate>(gate_options);
    auto refused = std::make_shared<rt::ThrottledLog>(node.log());
    for (const char* topic : {"joint_targets/arm", "joint_targets/head"}) {
      node.subscribe_with_origin<conbe_msgs::msg::JointTargets>(
          topic, rt::Qos::Command,
          [&h, refused, topic = std::string(topic)](const conbe_msgs::msg::JointTargets& m, const rt::SampleOrigin& from) {
            if (const hw::GateVerdict v = h.gate->admit(from.writer_guid, from.participant, std::chrono::steady_clock::now());
                v != hw::GateVerdict::Accepted) {
              const std::string who = from.participant.empty() ? "an unnamed participant" : "participant '" + from.participant + "'";
              refused->warn(topic + from.writer_guid + hw::to_string(v),
                            topic + " from " + who + " (writer " + from.writer_guid + "): " + hw::to_string(v));
              return;
            }
            hw::TargetCommand c;
            c.names.assign(m.name().begin(), m.name().end());
            c.position_rad = m.position_rad();
            c.velocity_rad_s = m.velocity_rad_s();
            c.torque_limit_ratio = m.torque_limit_ratio();
            c.frame_seq = m.frame().seq();
            c.source_publish_time_ns = m.frame().source_publish_time_ns();
            c.frame_id = m.frame().header().frame_id();
            c.stamp_ns = rt::to_ns(m.frame().header().stamp());
            const hw::TargetResult r = h.driver->set_targets(c, std::chrono::steady_clock::now());
            // Rate-limited with a count: a publisher flooding NaN targets must not flood the log.
            if (!hw::accepted(r))
              refused->warn(topic + hw::to_string(r), topic + " frame " + std::to_string(c.frame_seq) + ": " + hw::to_string(r));
          });
    }

    // Outputs, from the cycle's latest snapshot.
    auto joint_pub = node.publisher<sensor_msgs::msg::JointState>("joint_states", rt::Qos::State);
    auto servo_pub = node.publisher<conbe_msgs::msg::ServoStates>("servo_states", rt::Qos::State);
    auto last_seq = std::make_shared<uint64_t>(0);
    node.every(hw::to_duration(1.0 / p.get_double("state_publish_rate_hz")), [&h, joint_pub, last_seq] {
      sensor_msgs::msg::JointState js;
      {
        std::lock_guard lock(h.mutex);
        if (h.snapshot_seq == *last_seq) return;
        *last_seq = h.snapshot_seq;
        for (const hw::JointReading& r : h.readings) {
          if (!r.have_state) continue;
          js.name().push_back(r.name);
          js.position().push_back(r.position_rad);
          js.velocity().push_back(r.velocity_rad_s);
          js.effort().push_back(r.load_ratio);  // signed fraction of max torque (see JointState.idl)
        }
      }
      js.header().stamp(rt::time_from_ns(rt::wall_clock_ns()));
      js.header().frame_id("conbe");
      joint_pub.publish(js);
    });
    node.every(hw::to_duration(1.0 / p.get_double("servo_states_rate_hz")), [&h, servo_pub, protocol] {
      conbe_msgs::msg::ServoStates ss;
      {
        std::lock_guard lock(h.mutex);
        for (const hw::JointReading& r : h.readings) {
          conbe_msgs::msg::ServoState s;
          s.joint(r.name);
          s.id(r.id);
          s.model_number(r.model_number);
          s.temperature_c(r.temperature_c);
          s.voltage_v(r.voltage_v);
          s.load_ratio(r.load_ratio);
          // 2.0: the hardware error status, whose input voltage (0), overheating (2) and overload (5)
          // bits are where Protocol 1.0's error byte has them.
          s.error_bits(protocol == hw::Protocol::V1 ? r.error_bits : r.hardware_error);
          s.torque_enabled(r.torque_enabled);
          s.responding(r.responding);
          s.timeouts(r.counters.timeouts);
          s.checksum_errors(r.counters.checksum_errors);
          s.retries(r.counters.retries);
          ss.servos().push_back(s);
        }
        ss.cycles(h.stats.cycles);
        ss.last_cycle_s(h.stats.last_cycle_s);
      }
      ss.header().stamp(rt::time_from_ns(rt::wall_clock_ns()));
      ss.header().frame_id("conbe");
      servo_pub.publish(ss);
    });
    // Diagnostics (1 Hz heartbeat of the runtime) and the event log.
    node.every(std::chrono::milliseconds(200), [&h, &node, protocol] {
      std::vector<std::string> events;
      std::vector<hw::JointReading> readings;
      hw::DriverStats st;
      hw::BusTotals bt;
      double p50, p99;
      uint64_t lat_n;
      {
        std::lock_guard lock(h.mutex);
        events.swap(h.events);
        readings = h.readings;
        st = h.stats;
        bt = h.totals;
        p50 = h.latency_p50_s;
        p99 = h.latency_p99_s;
        lat_n = h.latency_count;
      }
      for (const std::string& e : events) node.log().warn(e);
      if (h.failed) {
        node.set_status(rt::Health::Error, "serial port failed");
        node.shutdown(1);
        return;
      }
      size_t gone = 0, faulted = 0;
      for (const hw::JointReading& r : readings) {
        const std::string k = r.name + ".";
        node.set_value(k + "temperature_c", r.temperature_c);
        node.set_value(k + "voltage_v", r.voltage_v);
        node.set_value(k + "load_ratio", r.load_ratio);
        if (protocol == hw::Protocol::V1) {
          node.set_value(k + "error_bits", hw::describe_error_bits(r.error_bits));
        } else {
          node.set_value(k + "status_error", hw::p2::describe_status_error(r.error_bits));
          node.set_value(k + "hardware_error", hw::p2::describe_hardware_error(r.hardware_error));
        }
        node.set_value(k + "torque", r.torque_enabled ? std::string("on") : std::string("off: ") + hw::to_string(r.torque_off_reason));
        node.set_value(k + "responding", r.responding ? "yes" : "no");
        node.set_value(k + "timeouts", static_cast<double>(r.counters.timeouts));
        node.set_value(k + "checksum_errors", static_cast<double>(r.counters.checksum_errors));
        node.set_value(k + "error_replies", static_cast<double>(r.counters.error_replies));
        node.set_value(k + "retries", static_cast<double>(r.counters.retries));
        gone += r.responding ? 0 : 1;
        faulted += hw::is_fault(r.torque_off_reason) ? 1 : 0;
      }
      node.set_value("cycles", static_cast<double>(st.cycles));
      node.set_value("last_cycle_ms", st.last_cycle_s * 1e3);
      node.set_value("sync_writes", static_cast<double>(st.sync_writes));
      node.set_value("targets_accepted", static_cast<double>(st.targets_accepted));
      node.set_value("targets_rejected", static_cast<double>(st.targets_rejected));
      node.set_value("targets_clamped", static_cast<double>(st.targets_clamped));
      node.set_value("targets_stale", static_cast<double>(st.targets_stale));
      node.set_value("targets_refused_foreign", static_cast<double>(h.gate->refused_foreign()));
      node.set_value("targets_refused_rate", static_cast<double>(h.gate->refused_rate()));
      node.set_value("watchdog_trips", static_cast<double>(st.watchdog_trips));
      node.set_value("late_answers", static_cast<double>(st.late_answers));
      node.set_value("timeouts", static_cast<double>(bt.timeouts));
      node.set_value("checksum_errors", static_cast<double>(bt.checksum_errors));
      node.set_value("error_replies", static_cast<double>(bt.error_replies));
      node.set_value("retries", static_cast<double>(bt.retries));
      node.set_value("stray_replies", static_cast<double>(bt.stray_replies));
      node.set_value("latency_samples", static_cast<double>(lat_n));
      node.set_value("latency_p50_ms", p50 * 1e3);
      node.set_value("latency_p99_ms", p99 * 1e3);
      if (gone + faulted > 0)
        node.set_status(rt::Health::Warn, std::to_string(gone) + " servo(s) not answering, " + std::to_string(faulted) +
                                              " torque off on a fault");
      else
        node.set_status(rt::Health::Ok, "running");
    });

    h.thread = std::thread(cycle_loop, std::ref(h), p.get_double("cycle_rate_hz"),
                           static_cast<int>(p.get_int("rt_priority")), std::cref(log));
  }, conbe::rt::with_interface(conbe::rt::NodeOptions::described(
         "The only process that opens the Dynamixel bus (Protocol 1.0 or 2.0): joint_targets -> SYNC_WRITE, joint_states, diagnostics"),
     declared_topics()));

  // The Node is gone; its stop hook has normally left the arm safe already (this covers a setup
  // that failed after activation).
  leave_safe(h, log);
  if (h.gate && !h.gate->writers().empty()) log.info("target writers: ", h.gate->describe());
  if (h.driver) {
    const hw::BusTotals& t = h.bus->totals();
    const hw::DriverStats s = h.driver->stats();
    log.info("bus totals: cycles=", s.cycles, " requests=", t.requests, " sync_writes=", t.sync_writes, " sync_reads=", t.sync_reads,
             " timeouts=", t.timeouts, " checksum_errors=", t.checksum_errors, " error_replies=", t.error_replies,
             " retries=", t.retries, " stray_replies=", t.stray_replies, " io_errors=", t.io_errors,
             " targets_accepted=", s.targets_accepted, " targets_rejected=", s.targets_rejected,
             " targets_clamped=", s.targets_clamped, " targets_stale=", s.targets_stale,
             " targets_refused_foreign=", h.gate ? h.gate->refused_foreign() : 0,
             " targets_refused_rate=", h.gate ? h.gate->refused_rate() : 0, " watchdog_trips=", s.watchdog_trips,
             " faults_torque_off=", s.faults_torque_off, " vanish_events=", s.vanish_events, " late_answers=", s.late_answers,
             " latency_samples=", h.driver->latency().count(),
             " latency_p50_ms=", h.driver->latency().quantile_s(0.5) * 1e3,
             " latency_p99_ms=", h.driver->latency().quantile_s(0.99) * 1e3);
  }
  return code;
}
