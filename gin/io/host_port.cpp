#include "gin/io/host_port.h"

#include <cctype>
#include <stdexcept>

namespace gin::io {
namespace {

constexpr int kMaxPort = 65535;
constexpr const char* kAnyInterface = "0.0.0.0";

std::string trimmed(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

int parse_port(const std::string& digits, const std::string& text, bool listening) {
  const int lowest = listening ? 0 : 1;
  const std::string range = std::to_string(lowest) + ".." + std::to_string(kMaxPort);
  if (digits.empty()) throw std::invalid_argument("'" + text + "': the port is missing");
  bool numeric = digits.size() <= 5;
  for (const char c : digits) numeric = numeric && std::isdigit(static_cast<unsigned char>(c));
  if (!numeric)
    throw std::invalid_argument("'" + text + "': expected " +
                                (listening ? "[HOST:]PORT" : "HOST:PORT") + " with a port " +
                                range + ", got '" + digits + "'");
  const int port = std::stoi(digits);
  if (port < lowest || port > kMaxPort)
    throw std::invalid_argument("'" + text + "': port " + digits + " is out of range: allowed " +
                                range);
  return port;
}

}  // namespace

std::string HostPort::text() const {
  const bool v6 = host.find(':') != std::string::npos;
  return (v6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

HostPort parse_host_port(const std::string& text, bool listening) {
  const std::string t = trimmed(text);
  HostPort out;
  if (!t.empty() && t.front() == '[') {
    const std::size_t close = t.find(']');
    if (close == std::string::npos || close + 1 >= t.size() || t[close + 1] != ':')
      throw std::invalid_argument("'" + t + "': expected [IPV6]:PORT");
    out.host = t.substr(1, close - 1);
    out.port = parse_port(t.substr(close + 2), t, listening);
  } else {
    const std::size_t colon = t.rfind(':');
    if (colon == std::string::npos) {
      if (!listening) throw std::invalid_argument("'" + t + "': expected HOST:PORT");
      out.host = kAnyInterface;
      out.port = parse_port(t, t, listening);
      return out;
    }
    out.host = t.substr(0, colon);
    if (out.host.find(':') != std::string::npos)
      throw std::invalid_argument("'" + t + "': write an IPv6 address in brackets, [IPV6]:PORT");
    out.port = parse_port(t.substr(colon + 1), t, listening);
  }
  if (out.host.empty()) throw std::invalid_argument("'" + t + "': the host is missing");
  for (const char c : out.host)
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',')
      throw std::invalid_argument("'" + t + "': the host may not contain spaces or commas");
  return out;
}

std::vector<HostPort> parse_host_port_list(const std::string& text) {
  std::vector<HostPort> out;
  if (trimmed(text).empty()) return out;
  std::size_t from = 0;
  while (true) {
    const std::size_t comma = text.find(',', from);
    const std::string entry = text.substr(from, comma == std::string::npos ? comma : comma - from);
    if (trimmed(entry).empty())
      throw std::invalid_argument("an empty entry in '" + text + "' (expected HOST:PORT,...)");
    out.push_back(parse_host_port(entry));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  return out;
}

}  // namespace gin::io
