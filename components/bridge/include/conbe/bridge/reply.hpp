#pragma once
// What the socket side and the Bridge exchange about one client: its id, and what to do after one of
// its messages. C++17-clean: the socket side (websocketpp 0.8, which C++20 does not compile) includes it.

#include <cstdint>
#include <string>
#include <vector>

namespace conbe::bridge {

using ClientId = uint64_t;

/// A client's message to publish on DDS (only with client_publish).
struct ClientPublish {
  std::string dds_topic;
  std::string dds_type;
  std::vector<uint8_t> cdr;
};

/// What the caller must do after a client message.
struct Reply {
  std::vector<ClientPublish> publish;
  bool close = false;  // the client does not read its answers: close the connection
};

}  // namespace conbe::bridge
