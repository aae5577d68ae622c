#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

namespace gazed::testing {

/// A socket a process holds, from /proc: protocol ("udp", "tcp") and local IPv4 address.
struct SocketAddress {
  std::string protocol;
  std::string address;  ///< dotted quad, e.g. "127.0.0.1"
  int port = 0;
  bool listening = false;  ///< a TCP socket in LISTEN state
};

/// The IPv4 UDP and TCP sockets (bound or listening) that process `pid` holds. IPv6
/// sockets that carry IPv4 (::ffff:a.b.c.d) are reported by their IPv4 address.
std::vector<SocketAddress> SocketsOf(pid_t pid);

}  // namespace gazed::testing
