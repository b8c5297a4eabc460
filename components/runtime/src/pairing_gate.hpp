#pragma once
// The pairing gate: whether every pair of robot components on this host has paired, as each one
// reports in its heartbeat. Internal to the runtime; pure, so the rule is tested without DDS.
//
// The pairing watch (pairing_watch.hpp) heals a pair that Fast DDS never paired by restarting one
// side, but only after its timeout (20 s with DDS Security). A pair that does not involve the
// component that plays the frames (replay) would meanwhile lose every frame, and the stall detector
// (10 s) ends the run first. So before its first frame, a component that gates (NodeOptions::
// gates_pairing) waits until every component on its host says, in its heartbeat's `paired_pids`,
// that it has paired with every other one: a stalled pair anywhere is then healed before any frame
// is played, and the run's outputs are those of a run without a stall.

#include <chrono>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace conbe::rt::detail {

/// The diagnostics key under which a component lists the pids of the participants on its host
/// that it has paired with, every endpoint pair of theirs and its own that should match matched
/// ("412,415,433").
inline constexpr const char* kPairedPidsKey = "paired_pids";

/// A robot component on this host (not a monitoring one), as the gating component sees it.
struct GateMember {
  std::string name;
  long pid = 0;
  /// Whether it publishes a heartbeat (discovery shows its /diagnostics writer): then it must report.
  bool reports = false;
  /// What its newest heartbeat listed (none received yet: nullopt).
  std::optional<std::set<long>> paired_pids;
};

/// What the gate still waits for ("dopamine has not paired with motivation"), or nullopt when every
/// member that reports has paired with every other member. `members` holds the gating component too.
[[nodiscard]] std::optional<std::string> unpaired_pair(const std::vector<GateMember>& members);

/// The gate of one gating component: unpaired_pair, and until its members have stayed the same for
/// `settle`. A component the pairing watch restarted is missing for a moment (the launcher's backoff,
/// 0.5 s then 1 s, 2 s, and its start-up), and the gate must not open in that gap. The members it
/// first sees were there before the gating component: they count as settled.
class PairingGate {
 public:
  explicit PairingGate(std::chrono::milliseconds settle = std::chrono::milliseconds(3000)) : settle_(settle) {}
  /// What the gate waits for now, or nullopt when it is open.
  [[nodiscard]] std::optional<std::string> waits_for(const std::vector<GateMember>& members,
                                                     std::chrono::steady_clock::time_point now);

 private:
  std::chrono::milliseconds settle_;
  std::optional<std::set<long>> pids_;  // the members' pids at the last look
  std::chrono::steady_clock::time_point changed_at_{};
};

/// "412,415,433" for {412, 415, 433}, and back (a malformed list: nullopt).
[[nodiscard]] std::string format_pids(const std::set<long>& pids);
[[nodiscard]] std::optional<std::set<long>> parse_pids(const std::string& text);

}  // namespace conbe::rt::detail
