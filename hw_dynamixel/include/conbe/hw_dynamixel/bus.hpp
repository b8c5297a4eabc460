#pragma once
// The packet layer over a transport: one request, its reply, retries and counters.
//
//   PING / READ / WRITE: send, then wait for the servo's status until a deadline sized from the wire
//   time (out + reply bytes at the baud rate) + that servo's return delay + a margin.
//   SYNC_WRITE and broadcasts: no reply.
//   SYNC_READ (Protocol 2.0): one request, then each listed servo's status in turn; the deadline is
//   the sum of their return delays and reply bytes. A reply that is missing is a timeout of that
//   servo; one that is corrupted (or reports a checksum/instruction error) is asked again with a
//   READ of its own, within max_retries.
//
// The protocol (1.0 or 2.0) is the bus's, fixed at construction (PacketCodec): addresses and lengths
// are 16-bit for both, and 1.0 refuses what does not fit its 8 bits (BadRequest).
//
// Retry policy (bounded by max_retries): a reply that fails its checksum, or whose error byte says
// the servo saw a corrupted or unknown instruction (checksum/instruction bits), is retried.
// A timeout is not retried here: it is counted, and the caller decides (a vanished servo must not
// eat the bus). Every outcome is counted per servo so the diagnostics can show it.

#include "conbe/hw_dynamixel/bus_clock.hpp"
#include "conbe/hw_dynamixel/packet_codec.hpp"
#include "conbe/hw_dynamixel/protocol1.hpp"
#include "conbe/hw_dynamixel/transport.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace conbe::hw {

struct BusOptions {
  bool echo = false;              // the adapter returns our own bytes first: discard them
  double timeout_margin_s = 0.003;  // added to every reply deadline (scheduling, USB latency timer)
  int max_retries = 2;            // for corrupted replies and checksum/instruction error bits
};

enum class TxResult : uint8_t {
  Ok,          // a reply (or, for no-reply instructions, the packet went out); see Reply::error
  Timeout,     // no valid reply before the deadline
  Corrupt,     // replies kept failing their checksum (or had the wrong size) after all retries
  ServoError,  // the servo kept reporting checksum/instruction errors after all retries
  IoError,     // the port failed
  BadRequest,  // could not be encoded (programming error)
};
[[nodiscard]] const char* to_string(TxResult r);

struct Reply {
  uint8_t error = 0;  // the status error byte (1.0: error_bits.hpp; 2.0: status_error2.hpp)
  Bytes params;
};

/// One servo's part of a SYNC_READ.
struct SyncReadReply {
  uint8_t id = 0;
  TxResult result = TxResult::Timeout;
  Reply reply;
};

struct ServoCounters {
  uint32_t requests = 0;
  uint32_t timeouts = 0;
  uint32_t checksum_errors = 0;  // replies that failed our checksum or had the wrong length
  uint32_t error_replies = 0;    // replies with any error bit set
  uint32_t retries = 0;
  uint8_t last_error = 0;        // the last error byte received
};

struct BusTotals {
  uint64_t requests = 0;
  uint64_t sync_writes = 0;
  uint64_t sync_reads = 0;
  uint64_t timeouts = 0;
  uint64_t checksum_errors = 0;
  uint64_t error_replies = 0;
  uint64_t retries = 0;
  uint64_t stray_replies = 0;  // a reply from another id (a late answer to an earlier request)
  uint64_t io_errors = 0;
  uint64_t echoed_requests = 0;  // a "reply" identical to the request, byte for byte (echo: false)
};

class Bus {
 public:
  /// `clock` times the deadlines and the line (a simulated one in tests).
  Bus(Transport& transport, BusOptions options, BusClock& clock, Protocol protocol = Protocol::V1);
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  /// What the bus must know of each servo to size deadlines and expect replies.
  void set_return_delay_s(uint8_t id, double delay_s);
  void set_status_return_level(uint8_t id, uint8_t level);  // 0 PING only, 1 + READ, 2 all
  [[nodiscard]] double return_delay_s(uint8_t id) const { return servo(id).return_delay_s; }
  [[nodiscard]] uint8_t status_return_level(uint8_t id) const { return servo(id).status_return_level; }

  [[nodiscard]] TxResult ping(uint8_t id, Reply& reply);
  [[nodiscard]] TxResult read(uint8_t id, uint16_t address, uint16_t length, Reply& reply);
  /// Waits for the status only when the servo's status return level is 2.
  [[nodiscard]] TxResult write(uint8_t id, uint16_t address, std::span<const uint8_t> data, Reply& reply);
  [[nodiscard]] TxResult write_byte(uint8_t id, uint16_t address, uint8_t value, Reply& reply);
  [[nodiscard]] TxResult write_word(uint8_t id, uint16_t address, uint16_t value, Reply& reply);
  /// A register of 1, 2 or 4 bytes, little endian.
  [[nodiscard]] TxResult write_register(uint8_t id, Register r, uint32_t value, Reply& reply);
  [[nodiscard]] TxResult sync_write(uint16_t address, uint16_t length, std::span<const SyncWriteEntry> entries);
  /// Protocol 2.0: `out` gets one entry per id, in order. Returns IoError or BadRequest for the
  /// whole transaction, else Ok (each servo's own outcome is in its entry).
  [[nodiscard]] TxResult sync_read(uint16_t address, uint16_t length, std::span<const uint8_t> ids,
                                   std::vector<SyncReadReply>& out);
  /// WRITE to 0xFE (every servo, no reply).
  [[nodiscard]] TxResult broadcast_write(uint16_t address, std::span<const uint8_t> data);
  [[nodiscard]] Protocol protocol() const { return codec_.protocol(); }
  [[nodiscard]] const PacketCodec& codec() const { return codec_; }

  [[nodiscard]] const ServoCounters& counters(uint8_t id) const { return servo(id).counters; }
  [[nodiscard]] const BusTotals& totals() const { return totals_; }
  /// Whether the last reply taken was our own request, byte for byte: the port echoes what it is
  /// sent (a half-duplex adapter without echo cancellation, a loopback) and `echo` is off.
  [[nodiscard]] bool last_reply_was_echo() const { return last_reply_was_echo_; }
  [[nodiscard]] const BusOptions& options() const { return options_; }
  /// Start-up is not time-critical: it may use a wider margin than the cycle.
  void set_timeout_margin_s(double margin_s) { options_.timeout_margin_s = margin_s; }
  [[nodiscard]] const ParserCounters& parser_counters() const { return parser_.counters(); }
  [[nodiscard]] Transport& transport() { return *transport_; }
  /// A reopened port (the adapter came back): the counters stay, the parser and line state start
  /// afresh.
  void set_transport(Transport& transport);
  [[nodiscard]] BusClock& clock() { return clock_; }

 private:
  bool last_reply_was_echo_ = false;
  struct ServoInfo {
    double return_delay_s = 500e-6;  // factory default until told otherwise
    uint8_t status_return_level = 2;
    ServoCounters counters;
  };
  [[nodiscard]] const ServoInfo& servo(uint8_t id) const { return servos_[id]; }
  [[nodiscard]] ServoInfo& servo(uint8_t id) { return servos_[id]; }
  [[nodiscard]] TxResult transact(uint8_t id, const Bytes& packet, size_t reply_params, Reply& reply);
  [[nodiscard]] TxResult send_only(const Bytes& packet);
  /// Clears the parser and the port's input, and sends `packet`, as every request starts.
  [[nodiscard]] TxResult start_request(const Bytes& packet, Clock::time_point deadline);
  /// Reads what the line has until `deadline` into the parser; `n`: bytes read. An I/O error is
  /// counted here (totals_.io_errors). Shared by the single-reply and the SYNC_READ waits.
  [[nodiscard]] IoResult receive_more(Clock::time_point deadline, size_t& n);
  void count_reply_error(ServoInfo& info, uint8_t error);

  Transport* transport_;  // never null
  BusOptions options_;
  BusClock& clock_;
  PacketCodec codec_;
  StreamScanner parser_;
  std::array<ServoInfo, 256> servos_{};
  BusTotals totals_;
  Clock::time_point line_busy_until_{};  // when the bytes already written will have left the UART
  std::array<uint8_t, 512> rx_{};
};

}  // namespace conbe::hw
