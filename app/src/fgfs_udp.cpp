#include "app/fgfs_udp.h"

#include <netdb.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace b747::app::fgfs {
namespace {

[[noreturn]] void reject(std::string_view host_port, std::string_view why) {
  throw EndpointError("--fgfs '" + std::string(host_port) + "': " + std::string(why));
}

}  // namespace

Endpoint parse_endpoint(std::string_view host_port) {
  const std::size_t colon = host_port.rfind(':');
  if (colon == std::string_view::npos) reject(host_port, "expected HOST:PORT");
  std::string_view host = host_port.substr(0, colon);
  const std::string_view port = host_port.substr(colon + 1);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  } else if (host.find(':') != std::string_view::npos) {
    reject(host_port, "write an IPv6 address in brackets, as [::1]:5550");
  }
  if (host.empty()) reject(host_port, "the host is empty");
  unsigned value = 0;
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (error != std::errc{} || end != port.data() + port.size() || value < 1 || value > 65535)
    reject(host_port, "the port must be a number in 1..65535");
  return Endpoint{std::string(host), static_cast<std::uint16_t>(value)};
}

UdpSender::UdpSender(const Endpoint& endpoint, std::ostream& warnings)
    : target_(endpoint.host + ":" + std::to_string(endpoint.port)), warnings_(warnings) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_protocol = IPPROTO_UDP;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint.port);
  if (const int rc = getaddrinfo(endpoint.host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw EndpointError("--fgfs " + target_ + ": cannot resolve the host: " + gai_strerror(rc));
  for (const addrinfo* a = found; a != nullptr && socket_ < 0; a = a->ai_next) {
    socket_ = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (socket_ < 0) continue;
    std::memcpy(&address_, a->ai_addr, a->ai_addrlen);
    address_length_ = a->ai_addrlen;
  }
  const int socket_errno = errno;
  freeaddrinfo(found);
  if (socket_ < 0)
    throw EndpointError("--fgfs " + target_ + ": cannot open a UDP socket: " + std::strerror(socket_errno));
}

UdpSender::~UdpSender() { ::close(socket_); }

bool UdpSender::send(std::span<const std::uint8_t> datagram) noexcept {
  // MSG_DONTWAIT: a full socket buffer drops a frame instead of stalling the run.
  const ssize_t n = ::sendto(socket_, datagram.data(), datagram.size(), MSG_DONTWAIT | MSG_NOSIGNAL,
                             reinterpret_cast<const sockaddr*>(&address_), address_length_);
  if (n == static_cast<ssize_t>(datagram.size())) {
    ++sent_;
    return true;
  }
  if (failures_++ == 0) {
    const char* why = n < 0 ? std::strerror(errno) : "short write";
    warnings_ << "b747sim: warning: cannot send to FlightGear at " << target_ << " (" << why
              << "); the run goes on, further failures are only counted\n";
  }
  return false;
}

}  // namespace b747::app::fgfs
