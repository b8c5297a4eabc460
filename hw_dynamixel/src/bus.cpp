#include "conbe/hw_dynamixel/bus.hpp"

#include "conbe/hw_dynamixel/error_bits.hpp"
#include "conbe/hw_dynamixel/wire_timing.hpp"

#include <algorithm>

namespace conbe::hw {

const char* to_string(TxResult r) {
  switch (r) {
    case TxResult::Ok: return "ok";
    case TxResult::Timeout: return "timeout";
    case TxResult::Corrupt: return "corrupt reply";
    case TxResult::ServoError: return "servo error";
    case TxResult::IoError: return "i/o error";
    case TxResult::BadRequest: return "bad request";
  }
  return "?";
}

Bus::Bus(Transport& transport, BusOptions options, BusClock& clock, Protocol protocol)
    : transport_(&transport), options_(options), clock_(clock), codec_(protocol), parser_(codec_.format(), FrameKind::Status) {}

void Bus::set_transport(Transport& transport) {
  transport_ = &transport;
  parser_.reset();
  line_busy_until_ = {};
}

void Bus::set_return_delay_s(uint8_t id, double delay_s) { servo(id).return_delay_s = delay_s; }
void Bus::set_status_return_level(uint8_t id, uint8_t level) { servo(id).status_return_level = level; }

TxResult Bus::send_only(const Bytes& packet) {
  parser_.reset();
  transport_->discard_input();
  const double baud = transport_->baud_bps();
  const auto start = clock_.now();
  const auto deadline = start + to_duration(wire_time_s(packet.size(), baud) + options_.timeout_margin_s);
  if (transport_->write_all(packet, deadline) != IoResult::Ok) {
    ++totals_.io_errors;
    return TxResult::IoError;
  }
  // write() returns before the UART has sent the bytes: the next request queues behind them.
  line_busy_until_ = std::max(start, line_busy_until_) + to_duration(wire_time_s(packet.size(), baud));
  if (options_.echo) {
    // Consume our echo now so it cannot be mistaken for the next request's reply.
    parser_.expect_echo(packet);
    const auto echo_deadline = start + to_duration(2 * wire_time_s(packet.size(), baud) + options_.timeout_margin_s);
    Frame frame;
    while (parser_.echo_pending()) {
      size_t n = 0;
      const IoResult r = transport_->read_some(rx_, n, echo_deadline);
      if (n > 0) {
        parser_.push(std::span<const uint8_t>(rx_.data(), n));
        while (parser_.next(frame) != ParseResult::NeedMore) {
        }
      }
      if (r != IoResult::Ok) break;
    }
  }
  return TxResult::Ok;
}

IoResult Bus::receive_more(Clock::time_point deadline, size_t& n) {
  const IoResult io = transport_->read_some(rx_, n, deadline);
  if (n > 0) parser_.push(std::span<const uint8_t>(rx_.data(), n));
  if (io == IoResult::Error) ++totals_.io_errors;
  return io;
}

TxResult Bus::start_request(const Bytes& packet, Clock::time_point deadline) {
  parser_.reset();
  transport_->discard_input();
  if (options_.echo) parser_.expect_echo(packet);
  if (transport_->write_all(packet, deadline) != IoResult::Ok) {
    ++totals_.io_errors;
    return TxResult::IoError;
  }
  return TxResult::Ok;
}

void Bus::count_reply_error(ServoInfo& info, uint8_t error) {
  info.counters.last_error = error;
  if (error != 0) {
    ++info.counters.error_replies;
    ++totals_.error_replies;
  }
}

TxResult Bus::transact(uint8_t id, const Bytes& packet, size_t reply_params, Reply& reply) {
  ServoInfo& info = servo(id);
  const double baud = transport_->baud_bps();
  const size_t reply_bytes = reply_params + codec_.status_overhead_bytes();
  const size_t out_bytes = packet.size() * (options_.echo ? 2 : 1);
  const double timeout_s = reply_timeout_s(out_bytes, reply_bytes, baud, info.return_delay_s, options_.timeout_margin_s);
  TxResult last = TxResult::Timeout;
  for (int attempt = 0; attempt <= options_.max_retries; ++attempt) {
    if (attempt > 0) {
      ++info.counters.retries;
      ++totals_.retries;
    }
    ++info.counters.requests;
    ++totals_.requests;
    const auto start = std::max(clock_.now(), line_busy_until_);
    const auto deadline = start + to_duration(timeout_s);
    if (start_request(packet, deadline) != TxResult::Ok) return TxResult::IoError;
    bool retry = false;
    Frame frame;
    while (!retry) {
      ParseResult pr = parser_.next(frame);
      if (pr == ParseResult::NeedMore) {
        size_t n = 0;
        const IoResult io = receive_more(deadline, n);
        if (io == IoResult::Error) return TxResult::IoError;
        if (io == IoResult::Timeout && n == 0) {
          ++info.counters.timeouts;
          ++totals_.timeouts;
          return TxResult::Timeout;
        }
        continue;
      }
      if (pr == ParseResult::ChecksumError) {
        ++info.counters.checksum_errors;
        ++totals_.checksum_errors;
        last = TxResult::Corrupt;
        retry = true;
        break;
      }
      if (frame.id != id) {
        // A late answer to an earlier request (its deadline passed): still count what it reports.
        ++totals_.stray_replies;
        if (frame.code != 0) {
          ++servo(frame.id).counters.error_replies;
          ++totals_.error_replies;
        }
        continue;
      }
      if (frame.params.size() != reply_params) {
        ++info.counters.checksum_errors;
        ++totals_.checksum_errors;
        last = TxResult::Corrupt;
        retry = true;
        break;
      }
      // Our own request read back as its reply: an instruction byte taken for an error byte, its
      // parameters for data (an echoing port reads "model number 512" for READ 0, 2). Protocol 2.0
      // cannot fall for it: an instruction's code is never the status code 0x55.
      last_reply_was_echo_ = protocol() == Protocol::V1 && !options_.echo &&
                             packet.size() == frame.params.size() + kStatusOverheadBytes && packet[4] == frame.code &&
                             std::equal(frame.params.begin(), frame.params.end(), packet.begin() + 5);
      if (last_reply_was_echo_) ++totals_.echoed_requests;
      count_reply_error(info, frame.code);
      reply.error = frame.code;
      reply.params = std::move(frame.params);
      if (codec_.worth_retry(reply.error)) {
        last = TxResult::ServoError;
        retry = true;
        break;
      }
      return TxResult::Ok;
    }
  }
  return last;
}

TxResult Bus::ping(uint8_t id, Reply& reply) {
  Bytes packet;
  if (codec_.ping(id, packet) != EncodeResult::Ok) return TxResult::BadRequest;
  // 2.0's PING status carries model number (2) and firmware (1).
  return transact(id, packet, protocol() == Protocol::V1 ? 0 : 3, reply);
}

TxResult Bus::read(uint8_t id, uint16_t address, uint16_t length, Reply& reply) {
  Bytes packet;
  if (codec_.read(id, address, length, packet) != EncodeResult::Ok) return TxResult::BadRequest;
  if (servo(id).status_return_level < 1) return send_only(packet) == TxResult::Ok ? TxResult::Timeout : TxResult::IoError;
  return transact(id, packet, length, reply);
}

TxResult Bus::write(uint8_t id, uint16_t address, std::span<const uint8_t> data, Reply& reply) {
  Bytes packet;
  if (codec_.write(id, address, data, packet) != EncodeResult::Ok) return TxResult::BadRequest;
  if (id == kBroadcastId || servo(id).status_return_level < 2) {
    reply = Reply{};
    return send_only(packet);
  }
  return transact(id, packet, 0, reply);
}

TxResult Bus::write_byte(uint8_t id, uint16_t address, uint8_t value, Reply& reply) {
  const uint8_t data[] = {value};
  return write(id, address, data, reply);
}

TxResult Bus::write_word(uint8_t id, uint16_t address, uint16_t value, Reply& reply) {
  const uint8_t data[] = {lo_byte(value), hi_byte(value)};
  return write(id, address, data, reply);
}

TxResult Bus::write_register(uint8_t id, Register r, uint32_t value, Reply& reply) {
  uint8_t data[4];
  for (unsigned i = 0; i < r.size && i < 4; ++i) data[i] = static_cast<uint8_t>(value >> (8 * i));
  return write(id, r.address, std::span<const uint8_t>(data, std::min<size_t>(r.size, 4)), reply);
}

TxResult Bus::sync_write(uint16_t address, uint16_t length, std::span<const SyncWriteEntry> entries) {
  Bytes packet;
  if (codec_.sync_write(address, length, entries, packet) != EncodeResult::Ok) return TxResult::BadRequest;
  ++totals_.sync_writes;
  return send_only(packet);
}

TxResult Bus::sync_read(uint16_t address, uint16_t length, std::span<const uint8_t> ids, std::vector<SyncReadReply>& out) {
  out.assign(ids.size(), SyncReadReply{});
  for (size_t k = 0; k < ids.size(); ++k) out[k].id = ids[k];
  if (ids.empty()) return TxResult::Ok;
  Bytes packet;
  if (codec_.sync_read(address, length, ids, packet) != EncodeResult::Ok) return TxResult::BadRequest;
  ++totals_.sync_reads;
  // The servos answer one after the other, each its return delay after the previous reply.
  const double baud = transport_->baud_bps();
  double timeout_s = wire_time_s(packet.size() * (options_.echo ? 2 : 1), baud) + options_.timeout_margin_s;
  for (uint8_t id : ids) {
    timeout_s += servo(id).return_delay_s + wire_time_s(length + codec_.status_overhead_bytes(), baud);
    ++servo(id).counters.requests;
    ++totals_.requests;
  }
  const auto start = std::max(clock_.now(), line_busy_until_);
  const auto deadline = start + to_duration(timeout_s);
  if (start_request(packet, deadline) != TxResult::Ok) return TxResult::IoError;
  auto pending = [&out](uint8_t id) -> SyncReadReply* {
    for (SyncReadReply& r : out)
      if (r.id == id && r.result == TxResult::Timeout) return &r;
    return nullptr;
  };
  size_t open = ids.size();
  Frame frame;
  while (open > 0) {
    const ParseResult pr = parser_.next(frame);
    if (pr == ParseResult::NeedMore) {
      size_t n = 0;
      const IoResult io = receive_more(deadline, n);
      if (io == IoResult::Error) return TxResult::IoError;
      if (io == IoResult::Timeout && n == 0) break;
      continue;
    }
    SyncReadReply* r = pending(frame.id);
    if (pr == ParseResult::ChecksumError) {
      ++totals_.checksum_errors;
      if (r) {
        ++servo(frame.id).counters.checksum_errors;
        r->result = TxResult::Corrupt;
        --open;
      }
      continue;
    }
    if (!r) {
      ++totals_.stray_replies;  // a late answer to an earlier request, or a servo not asked
      if (frame.code != 0) {
        ++servo(frame.id).counters.error_replies;
        ++totals_.error_replies;
      }
      continue;
    }
    --open;
    ServoInfo& info = servo(frame.id);
    if (frame.params.size() != length) {
      ++info.counters.checksum_errors;
      ++totals_.checksum_errors;
      r->result = TxResult::Corrupt;
      continue;
    }
    count_reply_error(info, frame.code);
    r->reply.error = frame.code;
    r->reply.params = std::move(frame.params);
    r->result = codec_.worth_retry(r->reply.error) ? TxResult::ServoError : TxResult::Ok;
  }
  for (SyncReadReply& r : out) {
    if (r.result == TxResult::Timeout) {
      ++servo(r.id).counters.timeouts;
      ++totals_.timeouts;
    }
  }
  // Ask again, one READ each, what came back broken (a missing reply is the caller's to judge: a
  // vanished servo must not eat the bus).
  for (SyncReadReply& r : out) {
    if (r.result != TxResult::Corrupt && r.result != TxResult::ServoError) continue;
    if (options_.max_retries == 0) continue;
    ++servo(r.id).counters.retries;
    ++totals_.retries;
    const TxResult again = read(r.id, address, length, r.reply);
    if (again == TxResult::IoError) return TxResult::IoError;
    r.result = again;
  }
  return TxResult::Ok;
}

TxResult Bus::broadcast_write(uint16_t address, std::span<const uint8_t> data) {
  Bytes packet;
  if (codec_.write(kBroadcastId, address, data, packet) != EncodeResult::Ok) return TxResult::BadRequest;
  return send_only(packet);
}

}  // namespace conbe::hw
