// What a pose output costs the pipeline per frame: building the datagram from a FrameResult,
// encoding it (JSON, binary), and a whole publish() of the udp output to a receiver that is
// absent (a port nobody listens on), which must cost no more than a present one: the send never
// waits. Counters show how the kernel answered (sent, or dropped as unreachable).
#include <benchmark/benchmark.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "docksight/io/pose_datagram.hpp"
#include "docksight/units.hpp"
#include "udp_output.hpp"

using namespace docksight;

namespace {

core::FrameResult trackingResult() {
  core::FrameResult result;
  result.sequence = 1234;
  result.timestamp_ns = 123'400'000'000;
  result.state = core::TrackerState::Tracking;
  core::PoseSolution measurement;
  measurement.valid = true;
  measurement.pose.position_m = {7.4, 0.3, -0.1};
  measurement.covariance = core::Matrix6d::Identity() * 1e-4;
  result.measurement = measurement;
  core::PoseEstimate estimate;
  estimate.valid = true;
  estimate.pose.position_m = {7.41, 0.31, -0.11};
  estimate.pose.roll_rad = core::degToRad(5.4);
  estimate.pose.yaw_rad = core::degToRad(179.0);
  estimate.covariance = core::Matrix6d::Identity() * 1e-4;
  result.estimate = estimate;
  for (std::size_t i = 0; i < 5; ++i) result.identities.push_back({i, i, 0.9, "layout", false});
  return result;
}

// A UDP port that was free a moment ago and is closed now: nobody listens there.
int closedPort() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  ::close(fd);
  return ntohs(address.sin_port);
}

void BM_DatagramFromResult(benchmark::State& state) {
  const core::FrameResult result = trackingResult();
  for (auto _ : state) benchmark::DoNotOptimize(core::poseDatagramFrom(result, 0));
}
BENCHMARK(BM_DatagramFromResult)->Unit(benchmark::kMicrosecond);

void BM_EncodeJson(benchmark::State& state) {
  const core::PoseDatagram datagram = core::poseDatagramFrom(trackingResult(), 1);
  for (auto _ : state) benchmark::DoNotOptimize(core::encodePoseDatagramJson(datagram));
  state.counters["bytes"] = static_cast<double>(core::encodePoseDatagramJson(datagram).size());
}
BENCHMARK(BM_EncodeJson)->Unit(benchmark::kMicrosecond);

void BM_EncodeBinary(benchmark::State& state) {
  const core::PoseDatagram datagram = core::poseDatagramFrom(trackingResult(), 1);
  for (auto _ : state) benchmark::DoNotOptimize(core::encodePoseDatagramBinary(datagram));
  state.counters["bytes"] = static_cast<double>(core::encodePoseDatagramBinary(datagram).size());
}
BENCHMARK(BM_EncodeBinary)->Unit(benchmark::kMicrosecond);

void BM_DecodeJson(benchmark::State& state) {
  const QByteArray bytes = core::encodePoseDatagramJson(core::poseDatagramFrom(trackingResult(), 1));
  for (auto _ : state) benchmark::DoNotOptimize(core::decodePoseDatagram(bytes));
}
BENCHMARK(BM_DecodeJson)->Unit(benchmark::kMicrosecond);

void BM_DecodeBinary(benchmark::State& state) {
  const QByteArray bytes = core::encodePoseDatagramBinary(core::poseDatagramFrom(trackingResult(), 1));
  for (auto _ : state) benchmark::DoNotOptimize(core::decodePoseDatagram(bytes));
}
BENCHMARK(BM_DecodeBinary)->Unit(benchmark::kMicrosecond);

// state.range(0): 0 JSON, 1 binary.
void BM_PublishToAbsentReceiver(benchmark::State& state) {
  plugins::udp::UdpPoseOutput output;
  core::ParameterSet values = core::defaults(plugins::udp::udpOutputParameterBinder().schema());
  values.set("port", core::ParameterValue(static_cast<std::int64_t>(closedPort())));
  values.set("format", core::ParameterValue(std::string(state.range(0) == 0 ? "json" : "binary")));
  if (!output.configure(values) || !output.open()) {
    state.SkipWithError("the udp output cannot be opened");
    return;
  }
  const core::FrameResult result = trackingResult();
  for (auto _ : state) output.publish(result);
  const core::OutputCounters counters = output.counters();
  state.SetLabel(state.range(0) == 0 ? "json" : "binary");
  state.counters["sent"] = static_cast<double>(counters.sent);
  state.counters["dropped"] = static_cast<double>(counters.dropped);
  state.counters["failed"] = static_cast<double>(counters.failed);
}
BENCHMARK(BM_PublishToAbsentReceiver)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
