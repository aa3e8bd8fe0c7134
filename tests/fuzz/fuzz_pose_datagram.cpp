// Pose datagrams as `docksight-cli listen` receives them from the network: any bytes, either
// encoding. An accepted datagram must survive re-encoding in both forms unchanged (NaN where it
// had NaN), so that what listen prints with --json is what arrived.
#include <cmath>
#include <cstring>

#include "docksight/io/pose_datagram.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

namespace {

bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0 || a == b;
}

bool sameDatagram(const core::PoseDatagram& a, const core::PoseDatagram& b) {
  bool equal = a.version == b.version && a.frame_timestamp_ns == b.frame_timestamp_ns &&
               a.send_time_ns == b.send_time_ns && a.sequence == b.sequence && a.state == b.state &&
               a.single_frame == b.single_frame && a.pose_valid == b.pose_valid && a.homing_only == b.homing_only &&
               a.pose_source == b.pose_source && a.n_leds == b.n_leds && a.ambiguous == b.ambiguous &&
               same(a.identity_confidence, b.identity_confidence);
  for (auto member : {&core::PoseDatagram::x_m, &core::PoseDatagram::y_m, &core::PoseDatagram::z_m,
                      &core::PoseDatagram::range_m, &core::PoseDatagram::bearing_deg, &core::PoseDatagram::elevation_deg,
                      &core::PoseDatagram::roll_deg, &core::PoseDatagram::pitch_deg, &core::PoseDatagram::yaw_deg})
    equal = equal && same(a.*member, b.*member);
  for (std::size_t i = 0; i < a.covariance.size(); ++i) equal = equal && same(a.covariance[i], b.covariance[i]);
  return equal;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto datagram = core::decodePoseDatagram(fuzz::bytes(data, size));
  if (!datagram) return 0;
  const core::PoseDatagram& d = datagram.value();
  fuzz::require(d.version == core::kPoseDatagramVersion, "accepted datagram has the known version");
  auto binary = core::decodePoseDatagramBinary(core::encodePoseDatagramBinary(d));
  fuzz::require(binary.isOk(), "an accepted datagram re-encodes as binary");
  fuzz::require(sameDatagram(d, binary.value()), "the binary form round-trips every field");
  // JSON has no infinities: an infinite value (possible in a binary datagram) becomes null,
  // NaN; everything else must round-trip.
  bool finite_or_nan = true;
  for (double value : d.covariance) finite_or_nan = finite_or_nan && !std::isinf(value);
  for (auto member : {&core::PoseDatagram::x_m, &core::PoseDatagram::y_m, &core::PoseDatagram::z_m,
                      &core::PoseDatagram::range_m, &core::PoseDatagram::bearing_deg, &core::PoseDatagram::elevation_deg,
                      &core::PoseDatagram::roll_deg, &core::PoseDatagram::pitch_deg, &core::PoseDatagram::yaw_deg,
                      &core::PoseDatagram::identity_confidence})
    finite_or_nan = finite_or_nan && !std::isinf(d.*member);
  auto json = core::decodePoseDatagramJson(core::encodePoseDatagramJson(d));
  if (d.sequence <= static_cast<std::uint64_t>(INT64_MAX) && d.frame_timestamp_ns != INT64_MIN && d.send_time_ns != INT64_MIN) {
    fuzz::require(json.isOk(), "an accepted datagram re-encodes as JSON");
    if (finite_or_nan) fuzz::require(sameDatagram(d, json.value()), "the JSON form round-trips every field");
  }
  return 0;
}
