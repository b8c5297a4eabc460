#pragma once
// Notices a peer that discovery found but never paired with (issue 13: nothing hangs). Internal to
// the runtime; pure (no DDS, no clock of its own), so the decisions are tested alone.
//
// Every conbe participant has endpoints (ros_discovery_info, /diagnostics, parameters at least), and
// discovery shows them within about a second of the participant itself, two under a loaded test
// run with DDS Security on. Fast DDS 2.9 (Debian 12's) sometimes leaves one pair of participants
// that way for good: each has the other's participant announcement, renewed every second, and
// neither ever gets an endpoint of the other (the whole secured robot, 3 times in 28 launches
// under load: the DDS Security handshake or the secure endpoint discovery of that one pair stalls,
// silently). Their topics then never match, and the robot stalls at that pair. Nothing in Fast
// DDS's API restarts one pair's discovery; a new participant does. So one of the two, the one
// the launcher restarts, exits, and comes back as a new participant that pairs.
//
// Which one: both sides see the stall and must agree without talking (they cannot). Only a side
// whose launcher restarts it on failure (`restartable`, from CONBE_RESTARTABLE, announced to peers
// as conbe.restartable) ever goes, and only for a peer on its own host: a monitor on a laptop whose
// network loses discovery traffic must not restart the robot. The order: a monitoring participant
// (an observer: conbe-monitor, the bridge, the recorder) before a robot component, so that watching
// the robot never restarts a part of it; then a restartable side before one that is not; then the
// later-started one (it has done least); then the greater GUID prefix. A side that is not the one
// waits; if the stall outlasts a second timeout (the peer may not see it: only this side lacks the
// other's endpoints), a restartable side goes anyway, unless the peer is a monitoring one. With
// nobody to go the stall is reported, once, and stays: the stall detector names it.

#include <chrono>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace conbe::rt::detail {

/// The exit code of a component that leaves to be restarted as a new participant.
inline constexpr int kUnpairedExitCode = 4;

/// A remote participant as discovery shows it, for pairing.
struct PairingPeer {
  std::string prefix;                                 // its GUID prefix
  std::string name;                                   // participant name
  std::string host;                                   // conbe.host
  long pid = 0;
  bool observer = false;                              // a monitoring participant (conbe.observer)
  bool conbe = false;                                 // it announces conbe.pid: it has endpoints
  bool restartable = false;                           // its launcher restarts it (conbe.restartable)
  int64_t started_ns = 0;                             // its participant's creation (conbe.started_ns)
  std::chrono::steady_clock::time_point discovered;  // when this side first discovered it
  bool paired = false;    // this side's discovery has shown an endpoint of it (now or before)
  /// Since when one of its endpoints and one of this side's, which should match (same topic and
  /// type, compatible QoS), have been discovered and not matched: Fast DDS left that endpoint
  /// pair's (secure) matching stalled, while the participants did pair. Nullopt: all matched.
  std::optional<std::chrono::steady_clock::time_point> unmatched_since;
  std::string unmatched;  // that endpoint pair ("its writer on rt/conbe/behavior and our reader")
  bool refused = false;   // it will never pair with this side: the DDS Security handshake refused it,
                          // or it is secured and this side is not
  bool authenticated = false;  // its DDS Security handshake with this side succeeded (what a stall
                               // report says: the handshake, or what comes after it, stalled)
  /// A recorder (conbe.records): the DDS topic of this side's first writer on a topic it records
  /// that no reader of it has matched yet ("rt/conbe/features/hand"); "" when none is left. It
  /// subscribes only once discovery shows it the writer (Node::wait_until_paired waits for it).
  std::string unrecorded;
};

/// This participant, for pairing.
struct PairingSelf {
  std::string prefix;
  std::string host;
  bool observer = false;
  bool restartable = false;
  int64_t started_ns = 0;
};

struct PairingVerdict {
  enum class Action {
    None,         // every peer paired, or not yet overdue
    RestartSelf,  // exit so that the launcher starts a new participant
    WaitForPeer,  // the peer is the one to go (reported once)
    Stuck,        // nobody goes (reported once)
  };
  Action action = Action::None;
  PairingPeer peer;    // the unpaired peer the action is about
  double waited_s = 0;  // since this side discovered it
};

class PairingWatch {
 public:
  /// `timeout`: how long a conbe peer may go without an endpoint before it is a stall.
  explicit PairingWatch(std::chrono::milliseconds timeout);

  /// One look at the peers discovery shows now. A WaitForPeer or Stuck verdict is given once per
  /// peer (the caller logs it); RestartSelf every time it holds.
  [[nodiscard]] PairingVerdict look(const PairingSelf& self, const std::vector<PairingPeer>& peers,
                                    std::chrono::steady_clock::time_point now);

  [[nodiscard]] std::chrono::milliseconds timeout() const { return timeout_; }

 private:
  /// Whether, of the two, this side is the one to go (whether or not it can).
  [[nodiscard]] static bool self_goes_first(const PairingSelf& self, const PairingPeer& peer);

  std::chrono::milliseconds timeout_;
  std::set<std::string> reported_;  // peers whose WaitForPeer/Stuck verdict was given
};

/// The timeout from CONBE_PAIRING_TIMEOUT_S (seconds, > 0), else `fallback`. A value that is no
/// positive number is an error naming the variable (std::invalid_argument).
[[nodiscard]] std::chrono::milliseconds pairing_timeout_from_environment(std::chrono::milliseconds fallback);

}  // namespace conbe::rt::detail
