#pragma once
// The "udp" pose output: one pose datagram per frame (docksight/io/pose_datagram.hpp) sent from
// an unconnected, non-blocking UDP socket to the configured receiver. A send never waits: a
// receiver that is absent (port unreachable) or slow (socket buffer full) makes the datagram
// dropped and counted, never an error the pipeline sees.
#include <atomic>
#include <cstdint>
#include <string>

#include <sys/socket.h>

#include "docksight/interfaces/pose_output.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::udp {

enum class DatagramFormat { Json = 1, Binary };

// Each member is a parameter of metadata.json.
struct UdpOutputSettings final {
  std::string host;
  int port{};
  DatagramFormat format = DatagramFormat::Json;
  int every_nth_frame{};
};

const core::ParameterBinder<UdpOutputSettings>& udpOutputParameterBinder();

// A resolved receiver address.
struct UdpDestination final {
  sockaddr_storage address{};
  socklen_t length = 0;
  int family = 0;
};

// `host`:`port` resolved for UDP, or an error naming the parameter at fault.
core::Result<UdpDestination> resolveDestination(const std::string& host, int port);

class UdpPoseOutput final : public core::PoseOutput {
 public:
  UdpPoseOutput();
  ~UdpPoseOutput() override;
  UdpPoseOutput(const UdpPoseOutput&) = delete;
  UdpPoseOutput& operator=(const UdpPoseOutput&) = delete;

  core::Status configure(const core::ParameterSet& parameters) override;
  core::Status open() override;
  void publish(const core::FrameResult& result) override;
  void close() override;
  core::OutputCounters counters() const override;

  const UdpOutputSettings& settings() const { return settings_; }

 private:
  core::Status openSocket();
  void closeSocket();

  UdpOutputSettings settings_;
  UdpDestination destination_;
  int socket_ = -1;
  bool open_ = false;
  std::uint64_t frames_seen_ = 0;
  // Read by counters() from any thread while publish() runs on the pipeline's.
  std::atomic<std::uint64_t> sent_{0};
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<std::uint64_t> failed_{0};
  std::atomic<std::uint64_t> skipped_{0};
};

}  // namespace docksight::plugins::udp
