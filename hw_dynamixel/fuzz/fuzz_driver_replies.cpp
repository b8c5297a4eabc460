// libFuzzer target: the driver's own path through the status parsers (issue 16, item 3). Whatever
// bytes come back from the bus - Protocol 1.0 or 2.0, a SYNC_READ's replies or a READ's, garbage,
// truncated frames, wrong ids, wrong lengths, CRC errors - Bus and Driver must not crash, hang or
// read out of bounds, every reading stays finite, and no goal outside a joint's limits is ever
// reported as sent. The first input byte picks the options (bit 0: Protocol 2.0, bit 1: echo,
// bits 2..6: bytes handed out per read, bit 7: the simulator answers), the rest is either what the
// "servos" answer, in order, or (bit 7) what happens to each of the simulator's replies: two bytes
// per reply, pass / flip a byte / drop it / cut it short / duplicate it. Random bytes rarely pass a
// CRC-16; the simulator's real replies, broken a little, reach every path of the start-up and cycle.
#include "conbe/hw_dynamixel/bus.hpp"
#include "conbe/hw_dynamixel/driver.hpp"
#include "sim_bus.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace {

namespace hw = conbe::hw;

/// Hands out the fuzz input as the line's received bytes; what the host writes is swallowed.
class FuzzTransport final : public hw::Transport {
 public:
  FuzzTransport(std::span<const uint8_t> input, size_t chunk, hw::ManualClock& clock)
      : input_(input), chunk_(chunk), clock_(clock) {}
  hw::IoResult write_all(std::span<const uint8_t>, hw::Clock::time_point) override { return hw::IoResult::Ok; }
  hw::IoResult read_some(std::span<uint8_t> buffer, size_t& received, hw::Clock::time_point deadline) override {
    received = std::min({chunk_, buffer.size(), input_.size() - at_});
    std::copy_n(input_.begin() + static_cast<std::ptrdiff_t>(at_), received, buffer.begin());
    at_ += received;
    if (received == 0) {
      clock_.sleep_until(deadline);  // nothing more will come: the deadline passes
      return hw::IoResult::Timeout;
    }
    return hw::IoResult::Ok;
  }
  void discard_input() override {}
  [[nodiscard]] double baud_bps() const override { return 1e6; }

 private:
  std::span<const uint8_t> input_;
  size_t chunk_;
  size_t at_ = 0;
  hw::ManualClock& clock_;
};

/// conbe-dxl-sim's chain answers each request (no wire timing); the fuzz input breaks its replies.
class MutatedSimTransport final : public hw::Transport {
 public:
  MutatedSimTransport(hw::sim::SimBus& sim, std::span<const uint8_t> mutations, hw::ManualClock& clock)
      : sim_(sim), mutations_(mutations), clock_(clock) {}
  hw::IoResult write_all(std::span<const uint8_t> bytes, hw::Clock::time_point) override {
    for (hw::sim::Outgoing& o : sim_.receive(bytes, clock_.now())) {
      hw::Bytes reply = std::move(o.bytes);
      uint8_t op = 0, arg = 0;
      if (at_ + 1 < mutations_.size()) {
        op = mutations_[at_] % 5;
        arg = mutations_[at_ + 1];
        at_ += 2;
      }
      if (op == 1 && !reply.empty()) reply[arg % reply.size()] ^= static_cast<uint8_t>(1u << (arg % 8));
      if (op == 2) continue;
      if (op == 3) reply.resize(arg % (reply.size() + 1));
      rx_.insert(rx_.end(), reply.begin(), reply.end());
      if (op == 4) rx_.insert(rx_.end(), reply.begin(), reply.end());
    }
    return hw::IoResult::Ok;
  }
  hw::IoResult read_some(std::span<uint8_t> buffer, size_t& received, hw::Clock::time_point deadline) override {
    received = std::min(buffer.size(), rx_.size());
    std::copy_n(rx_.begin(), received, buffer.begin());
    rx_.erase(rx_.begin(), rx_.begin() + static_cast<std::ptrdiff_t>(received));
    if (received == 0) {
      clock_.sleep_until(deadline);
      return hw::IoResult::Timeout;
    }
    return hw::IoResult::Ok;
  }
  void discard_input() override { rx_.clear(); }
  [[nodiscard]] double baud_bps() const override { return 1e6; }

 private:
  hw::sim::SimBus& sim_;
  std::span<const uint8_t> mutations_;
  size_t at_ = 0;
  hw::ManualClock& clock_;
  hw::Bytes rx_;
};

hw::ServoConfig servo(const char* joint, uint8_t id, const char* model) {
  hw::ServoConfig c;
  c.joint = joint;
  c.id = id;
  c.model = hw::find_model(model);
  return c;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  const bool v2 = mode & 1;
  hw::ManualClock clock;
  const std::span<const uint8_t> input(data + 1, size - 1);
  std::vector<hw::ServoConfig> chain = v2 ? std::vector<hw::ServoConfig>{servo("a", 1, "XM430-W350"), servo("b", 2, "XL430-W250")}
                                          : std::vector<hw::ServoConfig>{servo("a", 1, "DX-117"), servo("b", 2, "RX-64")};
  hw::sim::SimConfig sc;
  sc.wire_timing = false;
  sc.echo = (mode & 2) != 0;
  sc.physics.supply_v = 12.0;
  hw::sim::SimBus sim(chain, sc, clock.now());
  FuzzTransport raw(input, 1 + ((mode >> 2) & 0x1F), clock);
  MutatedSimTransport mutated(sim, input, clock);
  hw::Transport& port = (mode & 0x80) ? static_cast<hw::Transport&>(mutated) : static_cast<hw::Transport&>(raw);
  hw::Bus bus(port, hw::BusOptions{(mode & 2) != 0, 0.001, 2}, clock, v2 ? hw::Protocol::V2 : hw::Protocol::V1);
  const std::map<std::string, hw::JointLimits> limits = {{"a", {-1.0, 1.0, 1.0, 0.0}}, {"b", {-0.5, 0.7, 1.0, 0.0}}};
  hw::DriverOptions o;
  o.ping_attempts = 1;
  o.vanish_after_timeouts = 2;
  hw::Driver driver(bus, chain, limits, o, [] { return int64_t{0}; });
  std::string message;
  if (driver.configure(message) == hw::StartResult::Ok && driver.activate(clock.now(), message) == hw::StartResult::Ok) {
    hw::TargetCommand t;
    t.names = {"a", "b"};
    t.position_rad = {5.0, -5.0};  // far outside: must be clamped whatever the replies say
    (void)driver.set_targets(t, clock.now());
    for (int k = 0; k < 8; ++k) {
      clock.advance(std::chrono::milliseconds(10));
      if (driver.cycle(clock.now()) == hw::CycleResult::IoError) break;
    }
  }
  for (const hw::JointReading& r : driver.readings()) {
    if (!std::isfinite(r.position_rad) || !std::isfinite(r.velocity_rad_s) || !std::isfinite(r.load_ratio)) std::abort();
    const double tick = 0.006;
    const hw::JointLimits& l = limits.at(r.name);
    if (r.goal_ticks != 0 && (r.goal_rad < l.min_rad - tick || r.goal_rad > l.max_rad + tick)) std::abort();
  }
  (void)driver.deactivate();
  return 0;
}
