// A UDP socket that sends datagrams to one HOST:PORT and never blocks or throws once open: a
// live viewer that is not there must not stop a run. The first failed send prints one warning;
// later failures are only counted.
#pragma once

#include <sys/socket.h>

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace b747::app::fgfs {

// A malformed HOST:PORT, a host that does not resolve, or a socket that cannot be opened:
// raised before the first tick, so the run has not started (a usage error).
class EndpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Endpoint {
  std::string host;  // a name, an IPv4 address, or an IPv6 address (written [::1]:5550)
  std::uint16_t port = 0;
};

// "localhost:5550", "192.168.1.7:5550", "[::1]:5550"; port 1..65535.
Endpoint parse_endpoint(std::string_view host_port);

class UdpSender {
 public:
  UdpSender(const Endpoint& endpoint, std::ostream& warnings);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  // true when the whole datagram went out.
  bool send(std::span<const std::uint8_t> datagram) noexcept;

  std::uint64_t sent() const { return sent_; }
  std::uint64_t failures() const { return failures_; }

 private:
  int socket_ = -1;
  sockaddr_storage address_{};
  socklen_t address_length_ = 0;
  std::string target_;  // for the warning
  std::ostream& warnings_;
  std::uint64_t sent_ = 0;
  std::uint64_t failures_ = 0;
};

}  // namespace b747::app::fgfs
