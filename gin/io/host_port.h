#pragma once
/// Network addresses as the configuration writes them: "HOST:PORT" (a name or an IPv4 address),
/// "[IPV6]:PORT", and lists of them separated by commas (env.workers_at, gin-env-worker
/// --listen).
#include <string>
#include <vector>

namespace gin::io {

struct HostPort {
  std::string host;  ///< a name or an address, without brackets
  int port = 0;      ///< 0..65535 (0 only where a listener may take any free port)

  /// "host:port", "[::1]:port" for an IPv6 address.
  std::string text() const;
};

/// Parses one address. `listening`: a bare "PORT" means every interface (host "0.0.0.0") and
/// port 0 (any free port) is allowed. Throws std::invalid_argument saying what is wrong.
HostPort parse_host_port(const std::string& text, bool listening = false);

/// Parses "a:1,b:2, c:3" (spaces around the commas ignored); "" gives no addresses. Ports must be
/// 1..65535. Throws std::invalid_argument naming the entry that is wrong.
std::vector<HostPort> parse_host_port_list(const std::string& text);

}  // namespace gin::io
