#pragma once
// An in-memory transport to a SimBus without wire timing: every reply is there as soon as the
// request is written, so the driver's logic can be tested fast and deterministically. Time is the
// rig's ManualClock (the bus and driver see the same one): the simulator's physics, vanish and
// overheat schedules run on it, never on the wall clock. A hook runs after the Nth write (to make a
// target arrive in the middle of a cycle).

#include "conbe/hw_dynamixel/bus_clock.hpp"
#include "conbe/hw_dynamixel/transport.hpp"
#include "sim_bus.hpp"

#include <deque>
#include <functional>

namespace conbe::hw::testing {

class SimTransport final : public Transport {
 public:
  SimTransport(sim::SimBus& bus, const BusClock& clock) : bus_(bus), clock_(clock) {}
  IoResult write_all(std::span<const uint8_t> bytes, Clock::time_point) override {
    ++writes_;
    const bool late = late_ && late_(bytes);
    Bytes sent(bytes.begin(), bytes.end());
    const Bytes request = sent;
    if (corrupt_ > 0 && !sent.empty()) {
      --corrupt_;
      sent.back() ^= 0x01;  // its checksum: the line flipped a bit
    }
    for (const sim::Outgoing& o : bus_.receive(sent, clock_.now()))
      if (!late && !(late_reply_ && late_reply_(request, o.bytes))) rx_.insert(rx_.end(), o.bytes.begin(), o.bytes.end());
    if (hook_ && writes_ == hook_at_) hook_();
    return IoResult::Ok;
  }
  IoResult read_some(std::span<uint8_t> buffer, size_t& received, Clock::time_point) override {
    received = 0;
    while (!rx_.empty() && received < buffer.size()) {
      buffer[received++] = rx_.front();
      rx_.pop_front();
    }
    return received > 0 ? IoResult::Ok : IoResult::Timeout;
  }
  void discard_input() override { rx_.clear(); }
  [[nodiscard]] double baud_bps() const override { return 1e6; }

  void on_write(uint64_t n, std::function<void()> hook) {
    hook_at_ = writes_ + n;
    hook_ = std::move(hook);
  }
  [[nodiscard]] uint64_t writes() const { return writes_; }
  /// The next `n` requests reach the servos with a broken checksum.
  void corrupt_next_requests(int n) { corrupt_ = n; }
  /// Requests for which `late` is true get their reply after every deadline (never, here): a servo
  /// that is there but answers late, as on a loaded host.
  void late_replies_for(std::function<bool(std::span<const uint8_t> request)> late) { late_ = std::move(late); }
  /// The same, reply by reply (one servo's part of a SYNC_READ).
  void late_replies_when(std::function<bool(std::span<const uint8_t> request, std::span<const uint8_t> reply)> late) {
    late_reply_ = std::move(late);
  }

 private:
  sim::SimBus& bus_;
  const BusClock& clock_;
  std::deque<uint8_t> rx_;
  uint64_t writes_ = 0;
  uint64_t hook_at_ = 0;
  int corrupt_ = 0;
  std::function<void()> hook_;
  std::function<bool(std::span<const uint8_t>)> late_;
  std::function<bool(std::span<const uint8_t>, std::span<const uint8_t>)> late_reply_;
};

}  // namespace conbe::hw::testing
