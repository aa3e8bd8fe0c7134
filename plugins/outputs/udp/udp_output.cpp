#include "udp_output.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <netdb.h>
#include <unistd.h>

#include "docksight/io/pose_datagram.hpp"
#include "plugin_metadata.hpp"

namespace docksight::plugins::udp {

namespace {

std::string prefixed(const std::string& message) { return std::string(kPluginId) + ": " + message; }

// The receiver cannot take the datagram now (absent, unreachable, or its buffer or ours is
// full): dropping it is the designed behaviour, not a failure.
bool receiverUnavailable(int error) {
  return error == EAGAIN || error == EWOULDBLOCK || error == ENOBUFS || error == ECONNREFUSED ||
         error == EHOSTUNREACH || error == ENETUNREACH || error == EHOSTDOWN || error == ENETDOWN;
}

}  // namespace

const core::ParameterBinder<UdpOutputSettings>& udpOutputParameterBinder() {
  using S = UdpOutputSettings;
  static const core::ParameterBinder<S> binder(
      core::schemaFromMetadataJson(kMetadataJson),
      {{"host", &S::host},
       {"port", &S::port},
       {"format", core::ParameterField<S>::choice(&S::format, {{"json", DatagramFormat::Json},
                                                               {"binary", DatagramFormat::Binary}})},
       {"every_nth_frame", &S::every_nth_frame}});
  return binder;
}

core::Result<UdpDestination> resolveDestination(const std::string& host, int port) {
  if (port < 1 || port > 65535) return core::Status::error("port " + std::to_string(port) + " is not a UDP port (1..65535)");
  if (host.empty()) return core::Status::error("host is empty: name the receiver's address");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int error = getaddrinfo(host.c_str(), service.c_str(), &hints, &found); error != 0 || !found) {
    if (found) freeaddrinfo(found);
    return core::Status::error("host '" + host + "' cannot be resolved: " + gai_strerror(error));
  }
  UdpDestination destination;
  std::memcpy(&destination.address, found->ai_addr, found->ai_addrlen);
  destination.length = static_cast<socklen_t>(found->ai_addrlen);
  destination.family = found->ai_family;
  freeaddrinfo(found);
  return destination;
}

UdpPoseOutput::UdpPoseOutput() : settings_(udpOutputParameterBinder().defaults()) {
  if (auto destination = resolveDestination(settings_.host, settings_.port)) destination_ = destination.value();
}

UdpPoseOutput::~UdpPoseOutput() { close(); }

core::Status UdpPoseOutput::configure(const core::ParameterSet& parameters) {
  auto next = udpOutputParameterBinder().apply(parameters, settings_);
  if (!next) return core::Status::error(prefixed(next.error()));
  auto destination = resolveDestination(next->host, next->port);
  if (!destination) return core::Status::error(prefixed(destination.error()));
  const bool family_changed = destination->family != destination_.family;
  settings_ = std::move(next).value();
  destination_ = destination.value();
  // A socket of the old address family cannot reach the new receiver.
  if (open_ && family_changed) {
    closeSocket();
    if (auto s = openSocket(); !s) {
      open_ = false;
      return s;
    }
  }
  return core::Status::ok();
}

core::Status UdpPoseOutput::openSocket() {
  socket_ = ::socket(destination_.family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (socket_ < 0) return core::Status::error(prefixed(std::string("cannot create a UDP socket: ") + std::strerror(errno)));
  return core::Status::ok();
}

void UdpPoseOutput::closeSocket() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

core::Status UdpPoseOutput::open() {
  if (open_) return core::Status::ok();
  if (destination_.length == 0) {
    auto destination = resolveDestination(settings_.host, settings_.port);
    if (!destination) return core::Status::error(prefixed(destination.error()));
    destination_ = destination.value();
  }
  if (auto s = openSocket(); !s) return s;
  open_ = true;
  frames_seen_ = 0;
  return core::Status::ok();
}

void UdpPoseOutput::close() {
  closeSocket();
  open_ = false;
}

void UdpPoseOutput::publish(const core::FrameResult& result) {
  if (!open_) return;
  const std::uint64_t index = frames_seen_++;
  if (index % static_cast<std::uint64_t>(settings_.every_nth_frame) != 0) {
    skipped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  const core::PoseDatagram datagram = core::poseDatagramFrom(result, core::systemTimeNs());
  const QByteArray bytes = settings_.format == DatagramFormat::Binary ? core::encodePoseDatagramBinary(datagram)
                                                                      : core::encodePoseDatagramJson(datagram);
  // MSG_DONTWAIT as well as the non-blocking socket: this call must never wait.
  const ssize_t written = ::sendto(socket_, bytes.constData(), static_cast<std::size_t>(bytes.size()),
                                   MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&destination_.address),
                                   destination_.length);
  if (written == static_cast<ssize_t>(bytes.size())) {
    sent_.fetch_add(1, std::memory_order_relaxed);
  } else if (written < 0 && receiverUnavailable(errno)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  } else {
    failed_.fetch_add(1, std::memory_order_relaxed);
  }
}

core::OutputCounters UdpPoseOutput::counters() const {
  core::OutputCounters counters;
  counters.sent = sent_.load(std::memory_order_relaxed);
  counters.dropped = dropped_.load(std::memory_order_relaxed);
  counters.failed = failed_.load(std::memory_order_relaxed);
  counters.skipped = skipped_.load(std::memory_order_relaxed);
  return counters;
}

}  // namespace docksight::plugins::udp
