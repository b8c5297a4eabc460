#include "pairing_watch.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace conbe::rt::detail {

PairingWatch::PairingWatch(std::chrono::milliseconds timeout) : timeout_(timeout) {}

bool PairingWatch::self_goes_first(const PairingSelf& self, const PairingPeer& peer) {
  if (self.observer != peer.observer) return self.observer;
  if (self.restartable != peer.restartable) return self.restartable;
  if (self.started_ns != peer.started_ns) return self.started_ns > peer.started_ns;
  return self.prefix > peer.prefix;
}

PairingVerdict PairingWatch::look(const PairingSelf& self, const std::vector<PairingPeer>& peers,
                                  std::chrono::steady_clock::time_point now) {
  PairingVerdict first_report;
  for (const auto& peer : peers) {
    if (!peer.conbe || peer.refused || (peer.paired && !peer.unmatched_since) || peer.prefix == self.prefix) {
      reported_.erase(peer.prefix);
      continue;
    }
    // Never paired: since it was discovered; paired but an endpoint pair never matched: since both
    // endpoints were there.
    const auto waited = now - (peer.paired ? *peer.unmatched_since : peer.discovered);
    if (waited < timeout_) continue;
    PairingVerdict v;
    v.peer = peer;
    v.waited_s = std::chrono::duration<double>(waited).count();
    const bool first = self_goes_first(self, peer);
    // The peer is the one to go, but a stall it may not see (only this side lacks the other's
    // endpoints) must not last: after a second timeout a restartable side goes itself, unless the
    // peer only watches.
    const bool may_go = self.restartable && peer.host == self.host;
    if (may_go && (first || (waited >= 2 * timeout_ && !(peer.observer && !self.observer)))) {
      v.action = PairingVerdict::Action::RestartSelf;
      return v;
    }
    if (reported_.count(peer.prefix) || first_report.action != PairingVerdict::Action::None) continue;
    reported_.insert(peer.prefix);
    const bool peer_goes = !first && peer.restartable && peer.host == self.host;
    v.action = peer_goes ? PairingVerdict::Action::WaitForPeer : PairingVerdict::Action::Stuck;
    first_report = v;
  }
  return first_report;
}

std::chrono::milliseconds pairing_timeout_from_environment(std::chrono::milliseconds fallback) {
  const char* text = std::getenv("CONBE_PAIRING_TIMEOUT_S");
  if (!text || !*text) return fallback;
  char* end = nullptr;
  const double seconds = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(seconds > 0) || seconds > 3600)
    throw std::invalid_argument(std::string("CONBE_PAIRING_TIMEOUT_S: expected seconds in (0, 3600], got '") + text + "'");
  return std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000));
}

}  // namespace conbe::rt::detail
