#pragma once
// The pose datagram: what a pose output (the "udp" output) sends for each frame and what
// `docksight-cli listen` decodes. Versioned; two encodings of the same fields:
//   JSON    one UTF-8 object, {"format": "docksight-pose", "version": 1, ...}; values a frame does
//           not have (no pose, no covariance) are null.
//   binary  kPoseDatagramBinarySize bytes, little-endian, magic "DSPD", the layout README.md
//           tabulates (byte offsets of every field); values a frame does not have are NaN.
// Decoding refuses a wrong magic, an unknown version, a wrong size, malformed JSON and missing
// or mistyped fields with a message that says which.
#include <array>
#include <cstdint>
#include <string>

#include <QByteArray>

#include "docksight/frame_result.hpp"
#include "docksight/status.hpp"
#include "docksight/tracker_state.hpp"

namespace docksight::core {

inline constexpr std::uint16_t kPoseDatagramVersion = 1;
inline constexpr char kPoseDatagramMagic[4] = {'D', 'S', 'P', 'D'};
inline constexpr std::size_t kPoseDatagramBinarySize = 408;
inline constexpr const char* kPoseDatagramFormat = "docksight-pose";

// Whose pose the datagram carries.
enum class PoseSource : std::uint8_t { None = 0, Solver = 1, Filter = 2 };

std::string toString(PoseSource source);

struct PoseDatagram final {
  std::uint16_t version = kPoseDatagramVersion;
  std::int64_t frame_timestamp_ns = 0;  // the frame's exposure time, the source's clock
  // When the datagram was sent: the sender's system clock (CLOCK_REALTIME), ns since the Unix
  // epoch, the clock live cameras stamp frames with, so send - frame is the latency.
  std::int64_t send_time_ns = 0;
  std::uint64_t sequence = 0;           // the frame's sequence number
  TrackerState state = TrackerState::Initializing;
  bool single_frame = false;            // solved on its own: no tracker ran, `state` means nothing
  bool pose_valid = false;              // x .. yaw hold a 6-DOF pose
  bool homing_only = false;             // only the direction (bearing, elevation) is known
  PoseSource pose_source = PoseSource::None;
  // Camera axes as in the results CSV: x along the optical axis, y right, z down (m).
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double range_m = 0.0, bearing_deg = 0.0, elevation_deg = 0.0;
  double roll_deg = 0.0, pitch_deg = 0.0, yaw_deg = 0.0;
  // Row-major 6x6 covariance of (x, y, z, roll, pitch, yaw) in m and rad (m^2, m rad, rad^2):
  // the filter's when its pose is sent, else the solver's; NaN when there is none.
  std::array<double, 36> covariance{};
  std::uint32_t n_leds = 0;             // identified LEDs (the results CSV's n_leds)
  // The least confidence (0..1) among the frame's identified LEDs; NaN without any.
  double identity_confidence = 0.0;
  // The solver found two or more poses that fit about equally, or an LED's identity is
  // ambiguous.
  bool ambiguous = false;
};

// The datagram of one frame's result, sent at `send_time_ns`. Fields the frame lacks are NaN.
PoseDatagram poseDatagramFrom(const FrameResult& result, std::int64_t send_time_ns);
// The system clock now, in ns since the Unix epoch.
std::int64_t systemTimeNs();

QByteArray encodePoseDatagramJson(const PoseDatagram& datagram);
QByteArray encodePoseDatagramBinary(const PoseDatagram& datagram);
Result<PoseDatagram> decodePoseDatagramJson(const QByteArray& bytes);
Result<PoseDatagram> decodePoseDatagramBinary(const QByteArray& bytes);
// Either encoding, told apart by the binary magic or a leading '{'.
Result<PoseDatagram> decodePoseDatagram(const QByteArray& bytes);

}  // namespace docksight::core
