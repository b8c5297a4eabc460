#include "discovery_graph.hpp"

#include "conbe/runtime/schema_registry.hpp"

#include <sstream>

namespace conbe::rt::detail {

std::string to_string(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

std::string guid_prefix(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::ostringstream out;
  out << guid.guidPrefix;
  return out.str();
}

namespace {
bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

/// Whether DDS would match them (same topic and type): a reliable reader only a reliable writer, a
/// transient-local reader only a transient-local writer.
bool would_match(const conbe::rt::EndpointInfo& writer, const conbe::rt::EndpointInfo& reader) {
  return writer.topic == reader.topic && writer.type_name == reader.type_name && (!reader.reliable || writer.reliable) &&
         (!reader.transient_local || writer.transient_local);
}
}  // namespace

bool DiscoveryGraph::participant_discovered(const GUID& guid, const ParticipantRecord& record,
                                            std::chrono::steady_clock::time_point seen) {
  const std::string prefix = guid_prefix(guid);
  std::lock_guard lock(mutex_);
  // Back after a drop: no longer waiting to come back, so dropped_ holds only the ones still gone.
  const bool returned = participants_.count(prefix) == 0 && dropped_.erase(prefix) > 0;
  if (returned) came_back_.insert(prefix);
  participants_[prefix] = record;
  first_seen_.emplace(prefix, seen);
  changed();
  return returned;
}

std::optional<ParticipantRecord> DiscoveryGraph::participant_removed(const GUID& guid, bool dropped) {
  const std::string prefix = guid_prefix(guid);
  std::lock_guard lock(mutex_);
  std::optional<ParticipantRecord> gone;
  if (const auto p = participants_.find(prefix); p != participants_.end()) gone = p->second;
  if (dropped) dropped_.insert(prefix);
  came_back_.erase(prefix);
  participants_.erase(prefix);
  authenticated_.erase(prefix);
  first_seen_.erase(prefix);
  paired_.erase(prefix);
  for (auto it = endpoints_.begin(); it != endpoints_.end();) it = starts_with(it->first, prefix) ? endpoints_.erase(it) : std::next(it);
  for (auto it = endpoint_seen_.begin(); it != endpoint_seen_.end();)
    it = starts_with(it->first, prefix) ? endpoint_seen_.erase(it) : std::next(it);
  for (auto it = matched_.begin(); it != matched_.end();) it = starts_with(it->second, prefix) ? matched_.erase(it) : std::next(it);
  forget_nodes(prefix);
  changed();
  return gone;
}

void DiscoveryGraph::participant_authenticated(const GUID& guid, bool authorized) {
  std::lock_guard lock(mutex_);
  authenticated_[guid_prefix(guid)] = authorized;
  changed();
}

void DiscoveryGraph::endpoint_discovered(bool removed, bool is_publisher, const GUID& guid, const std::string& topic,
                                         const std::string& type, bool reliable, bool transient_local) {
  const std::string id = to_string(guid);
  std::lock_guard lock(mutex_);
  if (removed) {
    endpoints_.erase(id);
    endpoint_seen_.erase(id);
    for (auto it = matched_.begin(); it != matched_.end();) it = it->second == id ? matched_.erase(it) : std::next(it);
  } else {
    endpoints_[id] = {topic, type, is_publisher, "", "", 0, id, reliable, transient_local, ""};
    endpoint_seen_.emplace(id, std::chrono::steady_clock::now());
    paired_.insert(guid_prefix(guid));
  }
  changed();
}

void DiscoveryGraph::add_local(const GUID& guid, bool is_publisher, const std::string& topic, const std::string& type,
                               Qos qos, const ParticipantRecord& self) {
  const std::string id = to_string(guid);
  std::lock_guard lock(mutex_);
  participants_[guid_prefix(guid)] = self;
  endpoints_[id] = {topic, type, is_publisher, "", "", 0, id, qos != Qos::Sensor, qos == Qos::State || qos == Qos::StateAll, ""};
  endpoint_seen_.emplace(id, std::chrono::steady_clock::now());
  changed();
}

void DiscoveryGraph::remove_local(const GUID& guid) {
  const std::string id = to_string(guid);
  std::lock_guard lock(mutex_);
  endpoints_.erase(id);
  endpoint_seen_.erase(id);
  for (auto it = matched_.begin(); it != matched_.end();) it = it->first == id ? matched_.erase(it) : std::next(it);
  changed();
}

void DiscoveryGraph::endpoint_matched(const GUID& local, const GUID& remote, bool matched) {
  std::lock_guard lock(mutex_);
  const auto pair = std::make_pair(to_string(local), to_string(remote));
  if (matched) matched_.insert(pair);
  else matched_.erase(pair);
  changed();
}

void DiscoveryGraph::set_nodes(const GUID& participant, const std::map<GUID, std::string>& node_of_endpoint) {
  std::lock_guard lock(mutex_);
  forget_nodes(guid_prefix(participant));
  for (const auto& [endpoint, node] : node_of_endpoint) node_of_[to_string(endpoint)] = node;
  changed();
}

std::vector<EndpointInfo> DiscoveryGraph::endpoints() const {
  std::lock_guard lock(mutex_);
  std::vector<EndpointInfo> out;
  for (const auto& [guid, e] : endpoints_) {
    EndpointInfo info = e;
    if (const auto n = node_of_.find(guid); n != node_of_.end()) info.node = n->second;
    for (const auto& [prefix, p] : participants_)
      if (starts_with(guid, prefix)) {
        info.participant = p.name;
        info.host = p.host;
        info.pid = p.pid;
      }
    out.push_back(info);
  }
  return out;
}

std::vector<ParticipantInfo> DiscoveryGraph::participants(const std::string& self_prefix, bool secured) const {
  using Auth = ParticipantInfo::Authentication;
  std::lock_guard lock(mutex_);
  std::vector<ParticipantInfo> out;
  for (const auto& [prefix, p] : participants_) {
    if (prefix == self_prefix) continue;
    ParticipantInfo info{p.name, p.host, p.pid, prefix, p.identity, secured ? Auth::Pending : Auth::NotChecked};
    if (const auto a = authenticated_.find(prefix); a != authenticated_.end())
      info.authentication = a->second ? Auth::Authenticated : Auth::Refused;
    if (p.records) info.records = p.records->joined(", ");
    info.came_back = came_back_.count(prefix) > 0;
    out.push_back(info);
  }
  return out;
}

std::vector<PairingPeer> DiscoveryGraph::pairing_peers(const std::string& self_prefix, bool secured) const {
  std::lock_guard lock(mutex_);
  std::vector<PairingPeer> out;
  for (const auto& [prefix, p] : participants_) {
    if (prefix == self_prefix) continue;
    PairingPeer peer;
    peer.prefix = prefix;
    peer.name = p.name;
    peer.host = p.host;
    peer.pid = p.pid;
    peer.observer = p.observer;
    peer.conbe = p.conbe;
    peer.restartable = p.restartable;
    peer.started_ns = p.started_ns;
    if (const auto seen = first_seen_.find(prefix); seen != first_seen_.end()) peer.discovered = seen->second;
    if (const auto a = authenticated_.find(prefix); a != authenticated_.end()) {
      peer.refused = !a->second;
      peer.authenticated = a->second;
    }
    if (!secured && !p.identity.empty()) peer.refused = true;
    peer.paired = paired_.count(prefix) > 0;
    unmatched_endpoints(self_prefix, prefix, peer);
    if (p.records) unrecorded_writer(self_prefix, prefix, *p.records, peer);
    out.push_back(peer);
  }
  return out;
}

bool DiscoveryGraph::has_writer(const std::string& prefix, const std::string& topic) const {
  std::lock_guard lock(mutex_);
  // Keyed by GUID, whose text starts with its participant's prefix: its endpoints are one range.
  for (auto e = endpoints_.lower_bound(prefix); e != endpoints_.end() && starts_with(e->first, prefix); ++e)
    if (e->second.is_publisher && e->second.topic == topic) return true;
  return false;
}

void DiscoveryGraph::unrecorded_writer(const std::string& self_prefix, const std::string& peer_prefix,
                                       const TopicFilter& records, PairingPeer& peer) const {
  if (self_prefix.empty() || self_prefix == peer_prefix) return;
  for (auto l = endpoints_.lower_bound(self_prefix); l != endpoints_.end() && starts_with(l->first, self_prefix); ++l) {
    const auto& [local_id, local] = *l;
    // What conbe-record records: a writer's ROS topic that its filter keeps, of a type it has a schema for.
    const std::string ros_topic = ros_topic_of(local.topic);
    if (!local.is_publisher || ros_topic.empty() || !records.matches(ros_topic) || !find_schema(local.type_name)) continue;
    // The peer's endpoints' GUIDs all start with its prefix: the first pair of this writer at or after
    // it is one of them if any is.
    const auto m = matched_.lower_bound({local_id, peer_prefix});
    if (m != matched_.end() && m->first == local_id && starts_with(m->second, peer_prefix)) continue;
    // Not subscribed yet, or subscribed and not matched yet. A reader of the topic that can never
    // match this writer (it asked for more than the writer offers) is the recorder's choice: no wait.
    bool has_reader = false, can_match = false;
    for (auto r = endpoints_.lower_bound(peer_prefix); r != endpoints_.end() && starts_with(r->first, peer_prefix); ++r) {
      if (r->second.is_publisher || r->second.topic != local.topic) continue;
      has_reader = true;
      can_match = can_match || would_match(local, r->second);
    }
    if (!has_reader || can_match) {
      peer.unrecorded = local.topic;
      return;
    }
  }
}

void DiscoveryGraph::unmatched_endpoints(const std::string& self_prefix, const std::string& peer_prefix,
                                         PairingPeer& peer) const {
  if (self_prefix.empty() || self_prefix == peer_prefix) return;
  // Keyed by GUID, whose text starts with its participant's prefix: each participant's endpoints are
  // one range.
  for (auto l = endpoints_.lower_bound(self_prefix); l != endpoints_.end() && starts_with(l->first, self_prefix); ++l) {
    const auto& [local_id, local] = *l;
    for (auto r = endpoints_.lower_bound(peer_prefix); r != endpoints_.end() && starts_with(r->first, peer_prefix); ++r) {
      const auto& [remote_id, remote] = *r;
      if (remote.is_publisher == local.is_publisher) continue;
      if (!would_match(local.is_publisher ? local : remote, local.is_publisher ? remote : local)) continue;
      if (matched_.count({local_id, remote_id})) continue;
      const auto local_seen = endpoint_seen_.find(local_id);
      const auto remote_seen = endpoint_seen_.find(remote_id);
      if (local_seen == endpoint_seen_.end() || remote_seen == endpoint_seen_.end()) continue;
      const auto since = std::max(local_seen->second, remote_seen->second);
      if (peer.unmatched_since && *peer.unmatched_since <= since) continue;
      peer.unmatched_since = since;
      peer.unmatched = std::string("its ") + (remote.is_publisher ? "writer" : "reader") + " on " + remote.topic + " and our " +
                       (local.is_publisher ? "writer" : "reader");
    }
  }
}

int DiscoveryGraph::readers_of(const std::string& topic) const {
  std::lock_guard lock(mutex_);
  int n = 0;
  for (const auto& [guid, e] : endpoints_) n += !e.is_publisher && e.topic == topic;
  return n;
}

bool DiscoveryGraph::wait_for(const std::vector<std::string>& topics, std::chrono::milliseconds timeout,
                              const std::function<bool()>& stopped) {
  std::unique_lock lock(mutex_);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  auto complete = [&] {
    for (const auto& t : topics) {
      bool pub = false, sub = false;
      for (const auto& [guid, e] : endpoints_)
        if (e.topic == t) (e.is_publisher ? pub : sub) = true;
      if (!pub || !sub) return false;
    }
    return true;
  };
  while (!complete()) {
    if (stopped() || std::chrono::steady_clock::now() >= deadline) return false;
    cv_.wait_for(lock, std::chrono::milliseconds(50));
  }
  return true;
}

SampleOrigin DiscoveryGraph::origin_of(const GUID& guid) const {
  SampleOrigin o;
  o.writer_guid = to_string(guid);
  std::lock_guard lock(mutex_);
  if (const auto p = participants_.find(guid_prefix(guid)); p != participants_.end()) o.participant = p->second.name;
  return o;
}

void DiscoveryGraph::forget_nodes(const std::string& prefix) {
  for (auto it = node_of_.begin(); it != node_of_.end();) it = starts_with(it->first, prefix) ? node_of_.erase(it) : std::next(it);
}

}  // namespace conbe::rt::detail
