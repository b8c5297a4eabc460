#pragma once
// The byte transport under the bus: a serial port in production, anything that moves bytes in tests.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>

namespace conbe::hw {

using Clock = std::chrono::steady_clock;

enum class IoResult : uint8_t {
  Ok,
  Timeout,  // the deadline passed (a read may still have returned some bytes)
  Error,    // the device failed (errno logged by the implementation)
};
[[nodiscard]] const char* to_string(IoResult r);

class Transport {
 public:
  virtual ~Transport() = default;
  /// Writes every byte before `deadline`.
  [[nodiscard]] virtual IoResult write_all(std::span<const uint8_t> bytes, Clock::time_point deadline) = 0;
  /// Reads whatever is available, waiting until at least one byte arrives or `deadline` passes.
  /// `received` is the number of bytes stored in `buffer`.
  [[nodiscard]] virtual IoResult read_some(std::span<uint8_t> buffer, size_t& received,
                                           Clock::time_point deadline) = 0;
  /// Drops whatever the device has buffered in input (stale bytes of an earlier transaction).
  virtual void discard_input() = 0;
  /// The line speed, for wire-time deadlines.
  [[nodiscard]] virtual double baud_bps() const = 0;
};

}  // namespace conbe::hw
