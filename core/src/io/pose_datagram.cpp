#include "docksight/io/pose_datagram.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtEndian>

#include "docksight/units.hpp"

namespace docksight::core {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// Binary flag bits (byte 34).
constexpr std::uint8_t kFlagPoseValid = 1u << 0;
constexpr std::uint8_t kFlagHomingOnly = 1u << 1;
constexpr std::uint8_t kFlagSingleFrame = 1u << 2;
constexpr std::uint8_t kFlagAmbiguous = 1u << 3;

// Byte offsets of the binary layout (README.md, "Pose datagrams").
constexpr std::size_t kOffsetVersion = 4;
constexpr std::size_t kOffsetSize = 6;
constexpr std::size_t kOffsetFrameTimestamp = 8;
constexpr std::size_t kOffsetSendTime = 16;
constexpr std::size_t kOffsetSequence = 24;
constexpr std::size_t kOffsetState = 32;
constexpr std::size_t kOffsetPoseSource = 33;
constexpr std::size_t kOffsetFlags = 34;
constexpr std::size_t kOffsetLedCount = 36;
constexpr std::size_t kOffsetPose = 40;  // nine doubles: x, y, z, range, bearing, elevation, roll, pitch, yaw
constexpr std::size_t kOffsetIdentityConfidence = 112;
constexpr std::size_t kOffsetCovariance = 120;  // 36 doubles, row-major
static_assert(kOffsetCovariance + 36 * sizeof(double) == kPoseDatagramBinarySize);

// The pose's nine values in the order both encodings list them.
struct PoseField final {
  const char* name;
  double PoseDatagram::*member;
};
constexpr PoseField kPoseFields[] = {
    {"x_m", &PoseDatagram::x_m},           {"y_m", &PoseDatagram::y_m},
    {"z_m", &PoseDatagram::z_m},           {"range_m", &PoseDatagram::range_m},
    {"bearing_deg", &PoseDatagram::bearing_deg}, {"elevation_deg", &PoseDatagram::elevation_deg},
    {"roll_deg", &PoseDatagram::roll_deg}, {"pitch_deg", &PoseDatagram::pitch_deg},
    {"yaw_deg", &PoseDatagram::yaw_deg}};

template <typename T>
void put(char* out, std::size_t offset, T value) {
  qToLittleEndian(value, out + offset);
}

void putDouble(char* out, std::size_t offset, double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  put(out, offset, bits);
}

template <typename T>
T get(const char* in, std::size_t offset) {
  return qFromLittleEndian<T>(in + offset);
}

double getDouble(const char* in, std::size_t offset) {
  const auto bits = get<std::uint64_t>(in, offset);
  double value = 0.0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

QJsonValue numberOrNull(double value) { return std::isfinite(value) ? QJsonValue(value) : QJsonValue(QJsonValue::Null); }

std::optional<TrackerState> stateFromNumber(std::uint8_t value) {
  if (value < static_cast<std::uint8_t>(TrackerState::Initializing) || value > static_cast<std::uint8_t>(TrackerState::Lost))
    return std::nullopt;
  return static_cast<TrackerState>(value);
}

std::optional<PoseSource> poseSourceFromString(const std::string& text) {
  for (auto source : {PoseSource::None, PoseSource::Solver, PoseSource::Filter})
    if (toString(source) == text) return source;
  return std::nullopt;
}

// Field readers for the JSON form: each error names the field.
class DatagramFields final {
 public:
  explicit DatagramFields(const QJsonObject& object) : object_(object) {}

  Result<QJsonValue> required(const char* key) const {
    const auto it = object_.constFind(QLatin1String(key));
    if (it == object_.constEnd()) return Status::error("pose datagram: missing field '" + std::string(key) + "'");
    return QJsonValue(it.value());
  }
  Status wrong(const char* key, const char* what) const {
    return Status::error("pose datagram: field '" + std::string(key) + "' must be " + what);
  }
  Result<std::int64_t> integer(const char* key, std::int64_t min, std::int64_t max) const {
    auto value = required(key);
    if (!value) return value.status();
    const double number = value->toDouble(kNan);
    // Integers are compared as integers: timestamps in ns are beyond a double's exact range.
    const qint64 whole = value->toInteger(std::numeric_limits<qint64>::min());
    if (!value->isDouble() || !std::isfinite(number) || std::floor(number) != number ||
        whole == std::numeric_limits<qint64>::min() || whole < min || whole > max)
      return wrong(key, "a whole number in range");
    return static_cast<std::int64_t>(whole);
  }
  // A number, or null for a value the frame does not have (NaN).
  Result<double> number(const char* key) const {
    auto value = required(key);
    if (!value) return value.status();
    if (value->isNull()) return kNan;
    if (!value->isDouble()) return wrong(key, "a number or null");
    return value->toDouble();
  }
  Result<bool> boolean(const char* key) const {
    auto value = required(key);
    if (!value) return value.status();
    if (!value->isBool()) return wrong(key, "true or false");
    return value->toBool();
  }
  Result<std::string> string(const char* key) const {
    auto value = required(key);
    if (!value) return value.status();
    if (!value->isString()) return wrong(key, "a string");
    return value->toString().toStdString();
  }

 private:
  const QJsonObject& object_;
};

}  // namespace

std::string toString(PoseSource source) {
  switch (source) {
    case PoseSource::None: return "none";
    case PoseSource::Solver: return "solver";
    case PoseSource::Filter: return "filter";
  }
  return "unknown";
}

std::int64_t systemTimeNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

PoseDatagram poseDatagramFrom(const FrameResult& result, std::int64_t send_time_ns) {
  PoseDatagram d;
  d.frame_timestamp_ns = result.timestamp_ns;
  d.send_time_ns = send_time_ns;
  d.sequence = result.sequence;
  d.state = result.state;
  d.single_frame = result.single_frame;
  for (const auto& field : kPoseFields) d.*field.member = kNan;
  d.covariance.fill(kNan);
  const auto set_covariance = [&d](const Matrix6d& covariance) {
    for (int row = 0; row < 6; ++row)
      for (int column = 0; column < 6; ++column) d.covariance[static_cast<std::size_t>(row * 6 + column)] = covariance(row, column);
  };
  const PoseSolution* m = result.measurement ? &*result.measurement : nullptr;
  std::optional<Pose> pose;
  if (result.estimate && result.estimate->valid) {
    d.pose_source = PoseSource::Filter;
    pose = result.estimate->pose;
    set_covariance(result.estimate->covariance);
  } else if (m && m->valid && !m->homing_only) {
    d.pose_source = PoseSource::Solver;
    pose = m->pose;
    if (m->covariance) set_covariance(*m->covariance);
  } else if (m && m->valid && m->homing_only) {
    d.pose_source = PoseSource::Solver;
    d.homing_only = true;
    d.bearing_deg = radToDeg(m->bearing_rad);
    d.elevation_deg = radToDeg(m->elevation_rad);
  }
  if (pose) {
    d.pose_valid = true;
    d.x_m = pose->position_m.x();
    d.y_m = pose->position_m.y();
    d.z_m = pose->position_m.z();
    d.range_m = pose->range_m();
    d.bearing_deg = radToDeg(pose->bearing_rad());
    d.elevation_deg = radToDeg(pose->elevation_rad());
    d.roll_deg = radToDeg(pose->roll_rad);
    d.pitch_deg = radToDeg(pose->pitch_rad);
    d.yaw_deg = radToDeg(pose->yaw_rad);
  }
  d.n_leds = static_cast<std::uint32_t>(std::max(0, result.identifiedLedCount()));
  d.identity_confidence = kNan;
  d.ambiguous = m && m->ambiguous;
  for (const auto& identity : result.identities) {
    d.identity_confidence =
        std::isnan(d.identity_confidence) ? identity.confidence : std::min(d.identity_confidence, identity.confidence);
    d.ambiguous = d.ambiguous || identity.ambiguous;
  }
  return d;
}

QByteArray encodePoseDatagramJson(const PoseDatagram& d) {
  QJsonObject json{{"format", kPoseDatagramFormat},
                   {"version", d.version},
                   {"frame_timestamp_ns", static_cast<qint64>(d.frame_timestamp_ns)},
                   {"send_time_ns", static_cast<qint64>(d.send_time_ns)},
                   {"frame_sequence", static_cast<qint64>(d.sequence)},
                   {"state", QString::fromStdString(toString(d.state))},
                   {"single_frame", d.single_frame},
                   {"pose_valid", d.pose_valid},
                   {"homing_only", d.homing_only},
                   {"pose_source", QString::fromStdString(toString(d.pose_source))},
                   {"n_leds", static_cast<qint64>(d.n_leds)},
                   {"identity_confidence", numberOrNull(d.identity_confidence)},
                   {"ambiguous", d.ambiguous}};
  for (const auto& field : kPoseFields) json.insert(QLatin1String(field.name), numberOrNull(d.*field.member));
  const bool any_covariance = std::any_of(d.covariance.begin(), d.covariance.end(), [](double v) { return std::isfinite(v); });
  if (any_covariance) {
    QJsonArray covariance;
    for (double value : d.covariance) covariance.append(numberOrNull(value));
    json.insert("covariance", covariance);
  } else {
    json.insert("covariance", QJsonValue(QJsonValue::Null));
  }
  return QJsonDocument(json).toJson(QJsonDocument::Compact);
}

QByteArray encodePoseDatagramBinary(const PoseDatagram& d) {
  QByteArray bytes(static_cast<qsizetype>(kPoseDatagramBinarySize), '\0');
  char* out = bytes.data();
  std::memcpy(out, kPoseDatagramMagic, sizeof kPoseDatagramMagic);
  put<std::uint16_t>(out, kOffsetVersion, d.version);
  put<std::uint16_t>(out, kOffsetSize, static_cast<std::uint16_t>(kPoseDatagramBinarySize));
  put<std::int64_t>(out, kOffsetFrameTimestamp, d.frame_timestamp_ns);
  put<std::int64_t>(out, kOffsetSendTime, d.send_time_ns);
  put<std::uint64_t>(out, kOffsetSequence, d.sequence);
  put<std::uint8_t>(out, kOffsetState, static_cast<std::uint8_t>(d.state));
  put<std::uint8_t>(out, kOffsetPoseSource, static_cast<std::uint8_t>(d.pose_source));
  std::uint8_t flags = 0;
  if (d.pose_valid) flags |= kFlagPoseValid;
  if (d.homing_only) flags |= kFlagHomingOnly;
  if (d.single_frame) flags |= kFlagSingleFrame;
  if (d.ambiguous) flags |= kFlagAmbiguous;
  put<std::uint8_t>(out, kOffsetFlags, flags);
  put<std::uint32_t>(out, kOffsetLedCount, d.n_leds);
  std::size_t offset = kOffsetPose;
  for (const auto& field : kPoseFields) {
    putDouble(out, offset, d.*field.member);
    offset += sizeof(double);
  }
  putDouble(out, kOffsetIdentityConfidence, d.identity_confidence);
  for (std::size_t i = 0; i < d.covariance.size(); ++i) putDouble(out, kOffsetCovariance + i * sizeof(double), d.covariance[i]);
  return bytes;
}

Result<PoseDatagram> decodePoseDatagramBinary(const QByteArray& bytes) {
  const auto size = static_cast<std::size_t>(bytes.size());
  if (size < kOffsetFrameTimestamp)
    return Status::error("pose datagram: " + std::to_string(size) + " bytes, too short for the 8-byte header");
  const char* in = bytes.constData();
  if (std::memcmp(in, kPoseDatagramMagic, sizeof kPoseDatagramMagic) != 0)
    return Status::error("pose datagram: wrong magic (not \"DSPD\")");
  PoseDatagram d;
  d.version = get<std::uint16_t>(in, kOffsetVersion);
  if (d.version != kPoseDatagramVersion)
    return Status::error("pose datagram: unknown version " + std::to_string(d.version) + " (this build reads " +
                         std::to_string(kPoseDatagramVersion) + ")");
  const auto declared = get<std::uint16_t>(in, kOffsetSize);
  if (declared != kPoseDatagramBinarySize || size != kPoseDatagramBinarySize)
    return Status::error("pose datagram: wrong size: " + std::to_string(size) + " bytes received, " +
                         std::to_string(declared) + " declared, version " + std::to_string(kPoseDatagramVersion) +
                         " is " + std::to_string(kPoseDatagramBinarySize));
  d.frame_timestamp_ns = get<std::int64_t>(in, kOffsetFrameTimestamp);
  d.send_time_ns = get<std::int64_t>(in, kOffsetSendTime);
  d.sequence = get<std::uint64_t>(in, kOffsetSequence);
  const auto state = stateFromNumber(get<std::uint8_t>(in, kOffsetState));
  if (!state)
    return Status::error("pose datagram: unknown tracker state " + std::to_string(get<std::uint8_t>(in, kOffsetState)));
  d.state = *state;
  const auto source = get<std::uint8_t>(in, kOffsetPoseSource);
  if (source > static_cast<std::uint8_t>(PoseSource::Filter))
    return Status::error("pose datagram: unknown pose source " + std::to_string(source));
  d.pose_source = static_cast<PoseSource>(source);
  const auto flags = get<std::uint8_t>(in, kOffsetFlags);
  d.pose_valid = (flags & kFlagPoseValid) != 0;
  d.homing_only = (flags & kFlagHomingOnly) != 0;
  d.single_frame = (flags & kFlagSingleFrame) != 0;
  d.ambiguous = (flags & kFlagAmbiguous) != 0;
  d.n_leds = get<std::uint32_t>(in, kOffsetLedCount);
  std::size_t offset = kOffsetPose;
  for (const auto& field : kPoseFields) {
    d.*field.member = getDouble(in, offset);
    offset += sizeof(double);
  }
  d.identity_confidence = getDouble(in, kOffsetIdentityConfidence);
  for (std::size_t i = 0; i < d.covariance.size(); ++i) d.covariance[i] = getDouble(in, kOffsetCovariance + i * sizeof(double));
  return d;
}

Result<PoseDatagram> decodePoseDatagramJson(const QByteArray& bytes) {
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(bytes, &error);
  if (error.error != QJsonParseError::NoError)
    return Status::error("pose datagram: malformed JSON at byte " + std::to_string(error.offset) + ": " +
                         error.errorString().toStdString());
  if (!document.isObject()) return Status::error("pose datagram: the JSON is not an object");
  const QJsonObject object = document.object();
  const DatagramFields fields(object);
  auto format = fields.string("format");
  if (!format) return format.status();
  if (format.value() != kPoseDatagramFormat)
    return Status::error("pose datagram: format '" + format.value() + "' is not '" + kPoseDatagramFormat + "'");
  auto version = fields.integer("version", 0, std::numeric_limits<std::uint16_t>::max());
  if (!version) return version.status();
  if (version.value() != kPoseDatagramVersion)
    return Status::error("pose datagram: unknown version " + std::to_string(version.value()) + " (this build reads " +
                         std::to_string(kPoseDatagramVersion) + ")");
  PoseDatagram d;
  constexpr auto kMax = std::numeric_limits<std::int64_t>::max();
  constexpr auto kMin = std::numeric_limits<std::int64_t>::min() + 1;
  auto frame_time = fields.integer("frame_timestamp_ns", kMin, kMax);
  if (!frame_time) return frame_time.status();
  d.frame_timestamp_ns = frame_time.value();
  auto send_time = fields.integer("send_time_ns", kMin, kMax);
  if (!send_time) return send_time.status();
  d.send_time_ns = send_time.value();
  auto sequence = fields.integer("frame_sequence", 0, kMax);
  if (!sequence) return sequence.status();
  d.sequence = static_cast<std::uint64_t>(sequence.value());
  auto state = fields.string("state");
  if (!state) return state.status();
  const auto tracker_state = trackerStateFromString(state.value());
  if (!tracker_state) return fields.wrong("state", "Initializing, Acquiring, Tracking or Lost");
  d.state = *tracker_state;
  auto source = fields.string("pose_source");
  if (!source) return source.status();
  const auto pose_source = poseSourceFromString(source.value());
  if (!pose_source) return fields.wrong("pose_source", "none, solver or filter");
  d.pose_source = *pose_source;
  for (auto [key, target] : {std::pair{"single_frame", &d.single_frame}, {"pose_valid", &d.pose_valid},
                             {"homing_only", &d.homing_only}, {"ambiguous", &d.ambiguous}}) {
    auto value = fields.boolean(key);
    if (!value) return value.status();
    *target = value.value();
  }
  for (const auto& field : kPoseFields) {
    auto value = fields.number(field.name);
    if (!value) return value.status();
    d.*field.member = value.value();
  }
  auto leds = fields.integer("n_leds", 0, std::numeric_limits<std::uint32_t>::max());
  if (!leds) return leds.status();
  d.n_leds = static_cast<std::uint32_t>(leds.value());
  auto confidence = fields.number("identity_confidence");
  if (!confidence) return confidence.status();
  d.identity_confidence = confidence.value();
  auto covariance = fields.required("covariance");
  if (!covariance) return covariance.status();
  if (covariance->isNull()) {
    d.covariance.fill(kNan);
  } else {
    const QJsonArray values = covariance->toArray();
    if (!covariance->isArray() || values.size() != 36) return fields.wrong("covariance", "null or an array of 36 numbers");
    for (qsizetype i = 0; i < values.size(); ++i) {
      const QJsonValue value = values.at(i);
      if (!value.isNull() && !value.isDouble()) return fields.wrong("covariance", "null or an array of 36 numbers (or nulls)");
      d.covariance[static_cast<std::size_t>(i)] = value.isNull() ? kNan : value.toDouble();
    }
  }
  return d;
}

Result<PoseDatagram> decodePoseDatagram(const QByteArray& bytes) {
  if (bytes.size() >= 4 && std::memcmp(bytes.constData(), kPoseDatagramMagic, sizeof kPoseDatagramMagic) == 0)
    return decodePoseDatagramBinary(bytes);
  const QByteArray trimmed = bytes.trimmed();
  if (trimmed.startsWith('{')) return decodePoseDatagramJson(bytes);
  return Status::error("pose datagram: neither binary (magic \"DSPD\") nor JSON (a leading '{'), " +
                       std::to_string(bytes.size()) + " bytes");
}

}  // namespace docksight::core
