#include "pairing_gate.hpp"

#include <sstream>

namespace conbe::rt::detail {

std::optional<std::string> unpaired_pair(const std::vector<GateMember>& members) {
  for (const auto& m : members) {
    if (!m.reports) continue;
    if (!m.paired_pids) return m.name + " (pid " + std::to_string(m.pid) + ") has not reported its pairs yet";
    for (const auto& other : members)
      if (other.pid != m.pid && !m.paired_pids->count(other.pid))
        return m.name + " (pid " + std::to_string(m.pid) + ") has not paired with " + other.name + " (pid " +
               std::to_string(other.pid) + ")";
  }
  return std::nullopt;
}

std::optional<std::string> PairingGate::waits_for(const std::vector<GateMember>& members,
                                                  std::chrono::steady_clock::time_point now) {
  std::set<long> pids;
  for (const auto& m : members) pids.insert(m.pid);
  if (pids_ && pids != *pids_) changed_at_ = now;
  pids_ = std::move(pids);
  if (auto waits = unpaired_pair(members)) return waits;
  if (now - changed_at_ < settle_)
    return "the components on this host changed " +
           std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now - changed_at_).count()) +
           " ms ago (one restarting may not be back yet)";
  return std::nullopt;
}

std::string format_pids(const std::set<long>& pids) {
  std::string out;
  for (const long pid : pids) out += (out.empty() ? "" : ",") + std::to_string(pid);
  return out;
}

std::optional<std::set<long>> parse_pids(const std::string& text) {
  std::set<long> out;
  if (text.empty()) return out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos || item.size() > 10) return std::nullopt;
    out.insert(std::stol(item));
  }
  if (text.back() == ',') return std::nullopt;
  return out;
}

}  // namespace conbe::rt::detail
