// docksight-cli listen: receives pose datagrams (the "udp" output's), decodes either encoding
// and prints one line per datagram, readable or as JSON lines. For checking what a dock
// controller would receive, and for scripts.
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QCommandLineParser>

#include "commands.hpp"
#include "docksight/io/pose_datagram.hpp"
#include "docksight/stop_signals.hpp"

namespace docksight::cli {

namespace {

// Larger than any datagram DockSight sends; a longer one is cut and then refused by its size.
constexpr std::size_t kReceiveBufferBytes = 65536;

struct ListenOptions {
  std::string host = "0.0.0.0";
  int port = 0;
  long long count = 0;      // 0: no limit
  double timeout_s = 0.0;   // 0: wait for ever
  bool json = false;
};

core::Result<ListenOptions> listenOptionsFrom(const QCommandLineParser& parser) {
  ListenOptions options;
  if (!parser.isSet("port")) return core::Status::error("--port is required (0: any free port, printed on stderr)");
  bool ok = false;
  options.port = parser.value("port").toInt(&ok);
  if (!ok || options.port < 0 || options.port > 65535)
    return core::Status::error("--port must be a UDP port 0..65535, not '" + parser.value("port").toStdString() + "'");
  if (parser.isSet("host")) options.host = parser.value("host").toStdString();
  if (parser.isSet("count")) {
    options.count = parser.value("count").toLongLong(&ok);
    if (!ok || options.count < 0)
      return core::Status::error("--count must be a whole number >= 0 (0: no limit), not '" +
                                 parser.value("count").toStdString() + "'");
  }
  if (parser.isSet("timeout-s")) {
    options.timeout_s = parser.value("timeout-s").toDouble(&ok);
    if (!ok || !std::isfinite(options.timeout_s) || options.timeout_s < 0.0 || options.timeout_s > 1e6)
      return core::Status::error("--timeout-s must be a number of seconds from 0 (wait for ever) to 10^6, not '" +
                                 parser.value("timeout-s").toStdString() + "'");
  }
  options.json = parser.isSet("json");
  return options;
}

// A UDP socket bound to host:port, and the port it got (port 0 picks a free one).
struct BoundSocket {
  int fd = -1;
  int port = 0;
};

core::Result<BoundSocket> bindSocket(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int error = getaddrinfo(host.c_str(), service.c_str(), &hints, &found); error != 0 || !found) {
    if (found) freeaddrinfo(found);
    return core::Status::error("--host '" + host + "' cannot be resolved: " + gai_strerror(error));
  }
  BoundSocket bound;
  bound.fd = ::socket(found->ai_family, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (bound.fd < 0) {
    freeaddrinfo(found);
    return core::Status::error(std::string("cannot create a UDP socket: ") + std::strerror(errno));
  }
  // A controller that keeps up is the point of the datagrams; a deep buffer keeps a burst
  // (the pipeline catching up) from being lost here.
  const int buffer_bytes = 4 << 20;
  (void)::setsockopt(bound.fd, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  if (::bind(bound.fd, found->ai_addr, found->ai_addrlen) != 0) {
    const int error = errno;
    freeaddrinfo(found);
    ::close(bound.fd);
    return core::Status::error("cannot listen on " + host + ":" + std::to_string(port) + ": " + std::strerror(error));
  }
  freeaddrinfo(found);
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (::getsockname(bound.fd, reinterpret_cast<sockaddr*>(&address), &length) == 0) {
    if (address.ss_family == AF_INET) bound.port = ntohs(reinterpret_cast<sockaddr_in*>(&address)->sin_port);
    if (address.ss_family == AF_INET6) bound.port = ntohs(reinterpret_cast<sockaddr_in6*>(&address)->sin6_port);
  }
  return bound;
}

std::string readableLine(const core::PoseDatagram& d) {
  char line[512];
  const double t_s = static_cast<double>(d.frame_timestamp_ns) * 1e-9;
  const double age_ms = static_cast<double>(d.send_time_ns - d.frame_timestamp_ns) * 1e-6;
  const std::string state = d.single_frame ? std::string("single_frame") : core::toString(d.state);
  if (d.pose_valid) {
    std::snprintf(line, sizeof line,
                  "frame %llu  t=%.3f s  %-12s %-6s %u LEDs  x %.3f  y %.3f  z %.3f m  range %.3f m  bearing %.2f  "
                  "elevation %.2f  roll %.1f  pitch %.1f  yaw %.1f deg  id %.2f%s  sent-frame %.1f ms",
                  static_cast<unsigned long long>(d.sequence), t_s, state.c_str(), core::toString(d.pose_source).c_str(),
                  d.n_leds, d.x_m, d.y_m, d.z_m, d.range_m, d.bearing_deg, d.elevation_deg, d.roll_deg, d.pitch_deg,
                  d.yaw_deg, d.identity_confidence, d.ambiguous ? "  ambiguous" : "", age_ms);
  } else if (d.homing_only) {
    std::snprintf(line, sizeof line, "frame %llu  t=%.3f s  %-12s homing %u LEDs  bearing %.2f  elevation %.2f deg%s",
                  static_cast<unsigned long long>(d.sequence), t_s, state.c_str(), d.n_leds, d.bearing_deg,
                  d.elevation_deg, d.ambiguous ? "  ambiguous" : "");
  } else {
    std::snprintf(line, sizeof line, "frame %llu  t=%.3f s  %-12s no pose  %u LEDs",
                  static_cast<unsigned long long>(d.sequence), t_s, state.c_str(), d.n_leds);
  }
  return line;
}

}  // namespace

int runListenCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Receive DockSight pose datagrams (the udp output's, JSON or binary) and print one line per datagram. "
      "Undecodable datagrams are reported on stderr with the reason and skipped.");
  parser.addHelpOption();
  parser.addOption({"port", "UDP port to listen on (0: any free port; the port is printed on stderr).", "port"});
  parser.addOption({"host", "Local address to bind (default 0.0.0.0, every IPv4 interface).", "address"});
  parser.addOption({"count", "Exit after this many decoded datagrams (0: no limit).", "n"});
  parser.addOption({"timeout-s", "Exit after this many seconds without any datagram (0: wait for ever).", "seconds"});
  parser.addOption({"json", "Print each decoded datagram as one JSON object per line (the JSON datagram form)."});
  parser.process(arguments);
  auto options = listenOptionsFrom(parser);
  if (!options) {
    std::fprintf(stderr, "listen: %s\n", options.error().c_str());
    return 2;
  }
  auto bound = bindSocket(options->host, options->port);
  if (!bound) {
    std::fprintf(stderr, "listen: %s\n", bound.error().c_str());
    return 1;
  }
  const int fd = bound->fd;
  std::fprintf(stderr, "listen: listening on %s:%d\n", options->host.c_str(), bound->port);
  std::fflush(stderr);
  core::installStopSignals();

  std::string buffer(kReceiveBufferBytes, '\0');
  long long decoded = 0;
  long long undecodable = 0;
  using Clock = std::chrono::steady_clock;
  auto last_datagram = Clock::now();
  bool timed_out = false;
  while (!core::stopRequested() && (options->count == 0 || decoded < options->count)) {
    // Short polls so that a stop signal and the timeout are seen promptly.
    pollfd waiting{fd, POLLIN, 0};
    const int ready = ::poll(&waiting, 1, 200);
    if (ready < 0 && errno != EINTR) {
      std::fprintf(stderr, "listen: %s\n", std::strerror(errno));
      ::close(fd);
      return 1;
    }
    if (ready <= 0) {
      const double quiet_s = std::chrono::duration<double>(Clock::now() - last_datagram).count();
      if (options->timeout_s > 0.0 && quiet_s >= options->timeout_s) {
        timed_out = true;
        break;
      }
      continue;
    }
    const ssize_t received = ::recv(fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
    if (received < 0) continue;
    last_datagram = Clock::now();
    const QByteArray bytes(buffer.data(), static_cast<qsizetype>(received));
    auto datagram = core::decodePoseDatagram(bytes);
    if (!datagram) {
      ++undecodable;
      std::fprintf(stderr, "listen: undecodable datagram (%zd bytes): %s\n", received, datagram.error().c_str());
      continue;
    }
    ++decoded;
    const std::string line = options->json ? core::encodePoseDatagramJson(datagram.value()).toStdString()
                                           : readableLine(datagram.value());
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  ::close(fd);
  if (undecodable > 0) std::fprintf(stderr, "listen: %lld undecodable datagrams skipped\n", undecodable);
  if (core::stopRequested()) return core::stopExitCode();
  if (timed_out) {
    std::fprintf(stderr, "listen: no datagram for %g s; %lld decoded\n", options->timeout_s, decoded);
    // Fewer than asked for is a failure a script should see.
    return options->count > 0 && decoded < options->count ? 1 : 0;
  }
  return 0;
}

}  // namespace docksight::cli
