// The pose datagram (docksight/io/pose_datagram.hpp): every field round-trips through both
// encodings, a FrameResult maps onto the fields as documented, the corpus files written from
// README's byte layout by an independent script decode to what they say, and every malformed
// datagram is refused with a message saying why.
#include <QtTest>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <cstring>
#include <limits>

#include "docksight/io/pose_datagram.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

Q_DECLARE_METATYPE(docksight::core::PoseDatagram)

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Every field, with the name of the first that differs.
QString difference(const PoseDatagram& a, const PoseDatagram& b) {
  if (a.version != b.version) return "version";
  if (a.frame_timestamp_ns != b.frame_timestamp_ns) return "frame_timestamp_ns";
  if (a.send_time_ns != b.send_time_ns) return "send_time_ns";
  if (a.sequence != b.sequence) return "sequence";
  if (a.state != b.state) return "state";
  if (a.single_frame != b.single_frame) return "single_frame";
  if (a.pose_valid != b.pose_valid) return "pose_valid";
  if (a.homing_only != b.homing_only) return "homing_only";
  if (a.pose_source != b.pose_source) return "pose_source";
  const std::pair<const char*, double PoseDatagram::*> doubles[] = {
      {"x_m", &PoseDatagram::x_m}, {"y_m", &PoseDatagram::y_m}, {"z_m", &PoseDatagram::z_m},
      {"range_m", &PoseDatagram::range_m}, {"bearing_deg", &PoseDatagram::bearing_deg},
      {"elevation_deg", &PoseDatagram::elevation_deg}, {"roll_deg", &PoseDatagram::roll_deg},
      {"pitch_deg", &PoseDatagram::pitch_deg}, {"yaw_deg", &PoseDatagram::yaw_deg},
      {"identity_confidence", &PoseDatagram::identity_confidence}};
  for (const auto& [name, member] : doubles)
    if (!same(a.*member, b.*member)) return QString::fromLatin1(name);
  for (std::size_t i = 0; i < a.covariance.size(); ++i)
    if (!same(a.covariance[i], b.covariance[i])) return QString("covariance[%1]").arg(i);
  if (a.n_leds != b.n_leds) return "n_leds";
  if (a.ambiguous != b.ambiguous) return "ambiguous";
  return {};
}

PoseDatagram tracking() {
  PoseDatagram d;
  d.frame_timestamp_ns = 1'734'400'000'123'456'789;  // beyond a double's exact integers
  d.send_time_ns = 1'734'400'000'125'456'791;
  d.sequence = 9'007'199'254'740'993ULL;             // 2^53 + 1
  d.state = TrackerState::Tracking;
  d.pose_valid = true;
  d.pose_source = PoseSource::Filter;
  d.x_m = 7.41;
  d.y_m = 0.32;
  d.z_m = -0.11;
  d.range_m = 7.4176;
  d.bearing_deg = 2.47;
  d.elevation_deg = -0.85;
  d.roll_deg = 5.4;
  d.pitch_deg = -1.25;
  d.yaw_deg = 179.9;
  for (std::size_t i = 0; i < 36; ++i) d.covariance[i] = 1e-6 * static_cast<double>(i + 1) - 1.5e-5;
  d.n_leds = 5;
  d.identity_confidence = 0.93;
  d.ambiguous = false;
  return d;
}

PoseDatagram noPose() {
  PoseDatagram d;
  d.frame_timestamp_ns = 100'000'000;
  d.send_time_ns = 1'734'400'000'000'000'000;
  d.sequence = 1;
  d.state = TrackerState::Acquiring;
  for (auto member : {&PoseDatagram::x_m, &PoseDatagram::y_m, &PoseDatagram::z_m, &PoseDatagram::range_m,
                      &PoseDatagram::bearing_deg, &PoseDatagram::elevation_deg, &PoseDatagram::roll_deg,
                      &PoseDatagram::pitch_deg, &PoseDatagram::yaw_deg, &PoseDatagram::identity_confidence})
    d.*member = kNan;
  d.covariance.fill(kNan);
  return d;
}

PoseDatagram homing() {
  PoseDatagram d = noPose();
  d.state = TrackerState::Lost;
  d.homing_only = true;
  d.pose_source = PoseSource::Solver;
  d.bearing_deg = -3.5;
  d.elevation_deg = 1.25;
  d.n_leds = 1;
  d.identity_confidence = 0.6;
  d.ambiguous = true;
  return d;
}

PoseDatagram singleFrame() {
  PoseDatagram d = tracking();
  d.single_frame = true;
  d.state = TrackerState::Initializing;
  d.pose_source = PoseSource::Solver;
  d.frame_timestamp_ns = -5;  // a source's clock may start anywhere
  d.covariance[7] = kNan;     // a covariance with a missing entry stays so
  d.ambiguous = true;
  return d;
}

QByteArray corpusFile(const char* name) {
  QFile file(QStringLiteral(DOCKSIGHT_POSE_DATAGRAM_CORPUS_DIR "/") + QLatin1String(name));
  if (!file.open(QIODevice::ReadOnly)) qFatal("cannot read corpus file %s", name);
  return file.readAll();
}

QJsonObject jsonOf(const PoseDatagram& d) { return QJsonDocument::fromJson(encodePoseDatagramJson(d)).object(); }

QByteArray jsonBytes(const QJsonObject& object) { return QJsonDocument(object).toJson(QJsonDocument::Compact); }

}  // namespace

class TestPoseDatagram final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void roundTrip_data();
  void roundTrip();
  void binaryHasTheDocumentedSizeAndMagic();
  void jsonNamesItsFormatAndVersion();
  void documentedLayoutDecodes_data();
  void documentedLayoutDecodes();
  void fromFrameResultWithFilter();
  void fromFrameResultSolverOnly();
  void fromFrameResultWithoutPose();
  void fromFrameResultHoming();
  void binaryRefusals_data();
  void binaryRefusals();
  void jsonRefusals_data();
  void jsonRefusals();
  void everyJsonFieldIsRequired_data();
  void everyJsonFieldIsRequired();
  void neitherEncodingIsRefused();
};

void TestPoseDatagram::roundTrip_data() {
  QTest::addColumn<PoseDatagram>("datagram");
  QTest::addColumn<bool>("binary");
  const std::pair<const char*, PoseDatagram> cases[] = {
      {"tracking", tracking()}, {"no pose", noPose()}, {"homing", homing()}, {"single frame", singleFrame()}};
  for (const auto& [name, datagram] : cases) {
    QTest::addRow("%s, binary", name) << datagram << true;
    QTest::addRow("%s, json", name) << datagram << false;
  }
}

void TestPoseDatagram::roundTrip() {
  QFETCH(PoseDatagram, datagram);
  QFETCH(bool, binary);
  const QByteArray bytes = binary ? encodePoseDatagramBinary(datagram) : encodePoseDatagramJson(datagram);
  const auto specific = binary ? decodePoseDatagramBinary(bytes) : decodePoseDatagramJson(bytes);
  QVERIFY2(specific, specific.isOk() ? "" : specific.error().c_str());
  QCOMPARE(difference(specific.value(), datagram), QString());
  // The encoding is recognised by its first bytes.
  const auto recognised = decodePoseDatagram(bytes);
  QVERIFY2(recognised, recognised.isOk() ? "" : recognised.error().c_str());
  QCOMPARE(difference(recognised.value(), datagram), QString());
}

void TestPoseDatagram::binaryHasTheDocumentedSizeAndMagic() {
  const QByteArray bytes = encodePoseDatagramBinary(tracking());
  QCOMPARE(bytes.size(), qsizetype(408));
  QCOMPARE(bytes.left(4), QByteArray("DSPD"));
  QCOMPARE(static_cast<unsigned char>(bytes[4]), 1u);  // version, little-endian
  QCOMPARE(static_cast<unsigned char>(bytes[5]), 0u);
  QCOMPARE(static_cast<unsigned char>(bytes[6]), static_cast<unsigned char>(408 & 0xff));
  QCOMPARE(static_cast<unsigned char>(bytes[7]), static_cast<unsigned char>(408 >> 8));
  double x = 0.0;
  std::memcpy(&x, bytes.constData() + 40, sizeof x);  // this machine is little-endian
  QCOMPARE(x, 7.41);
}

void TestPoseDatagram::jsonNamesItsFormatAndVersion() {
  const QByteArray bytes = encodePoseDatagramJson(noPose());
  QVERIFY(!bytes.contains('\n'));  // one line per datagram for listen --json
  const QJsonObject json = QJsonDocument::fromJson(bytes).object();
  QCOMPARE(json.value("format").toString(), QString("docksight-pose"));
  QCOMPARE(json.value("version").toInt(), 1);
  QVERIFY(json.value("x_m").isNull());
  QVERIFY(json.value("covariance").isNull());
  QCOMPARE(json.value("state").toString(), QString("Acquiring"));
  QCOMPARE(json.value("pose_source").toString(), QString("none"));
}

// The corpus files were written by tests/fuzz/make_pose_datagram_corpus.py from README's
// layout, not by the encoder.
void TestPoseDatagram::documentedLayoutDecodes_data() {
  QTest::addColumn<QString>("file");
  QTest::newRow("binary") << "tracking.bin";
  QTest::newRow("json") << "tracking.json";
}

void TestPoseDatagram::documentedLayoutDecodes() {
  QFETCH(QString, file);
  const auto decoded = decodePoseDatagram(corpusFile(qPrintable(file)));
  QVERIFY2(decoded, decoded.isOk() ? "" : decoded.error().c_str());
  const PoseDatagram& d = decoded.value();
  QCOMPARE(d.frame_timestamp_ns, std::int64_t{1734400000123456789});
  QCOMPARE(d.send_time_ns, std::int64_t{1734400000125456789});
  QCOMPARE(d.sequence, std::uint64_t{1234});
  QCOMPARE(toString(d.state), toString(TrackerState::Tracking));
  QCOMPARE(toString(d.pose_source), toString(PoseSource::Filter));
  QVERIFY(d.pose_valid && !d.homing_only && !d.single_frame && !d.ambiguous);
  QCOMPARE(d.x_m, 7.41);
  QCOMPARE(d.y_m, 0.32);
  QCOMPARE(d.z_m, -0.11);
  QCOMPARE(d.roll_deg, 5.4);
  QCOMPARE(d.pitch_deg, -1.2);
  QCOMPARE(d.yaw_deg, 179.5);
  QCOMPARE(d.n_leds, 5u);
  QCOMPARE(d.identity_confidence, 0.93);
  QCOMPARE(d.covariance[0], 1e-4);
  QCOMPARE(d.covariance[35], 3e-4);
  QCOMPARE(d.covariance[5], 1e-5);   // row 0, column 5: row-major
  QCOMPARE(d.covariance[30], 1e-5);
  QCOMPARE(d.covariance[1], 0.0);
}

void TestPoseDatagram::fromFrameResultWithFilter() {
  FrameResult result;
  result.sequence = 42;
  result.timestamp_ns = 4'200'000'000;
  result.state = TrackerState::Tracking;
  PoseSolution measurement;
  measurement.valid = true;
  measurement.pose.position_m = {9.0, 0.0, 0.0};
  measurement.covariance = Matrix6d::Identity() * 4.0;
  measurement.ambiguous = true;
  result.measurement = measurement;
  PoseEstimate estimate;
  estimate.valid = true;
  estimate.pose.position_m = {6.0, 0.5, -0.25};
  estimate.pose.roll_rad = degToRad(10.0);
  estimate.pose.pitch_rad = degToRad(-5.0);
  estimate.pose.yaw_rad = degToRad(170.0);
  estimate.covariance = Matrix6d::Identity() * 0.01;
  estimate.covariance(0, 5) = 0.002;
  result.estimate = estimate;
  result.identities = {{0, 0, 0.9, "layout", false}, {1, 1, 0.7, "layout", false}, {2, 2, 0.8, "layout", false}};

  const PoseDatagram d = poseDatagramFrom(result, 4'250'000'000);
  QCOMPARE(d.sequence, std::uint64_t{42});
  QCOMPARE(d.frame_timestamp_ns, std::int64_t{4'200'000'000});
  QCOMPARE(d.send_time_ns, std::int64_t{4'250'000'000});
  QCOMPARE(toString(d.state), toString(TrackerState::Tracking));
  QCOMPARE(toString(d.pose_source), toString(PoseSource::Filter));
  QVERIFY(d.pose_valid);
  QCOMPARE(d.x_m, 6.0);
  QCOMPARE(d.y_m, 0.5);
  QCOMPARE(d.z_m, -0.25);
  QCOMPARE(d.range_m, estimate.pose.range_m());
  QCOMPARE(d.bearing_deg, radToDeg(estimate.pose.bearing_rad()));
  QCOMPARE(d.elevation_deg, radToDeg(estimate.pose.elevation_rad()));
  QCOMPARE(d.roll_deg, radToDeg(estimate.pose.roll_rad));
  QCOMPARE(d.pitch_deg, radToDeg(estimate.pose.pitch_rad));
  QCOMPARE(d.yaw_deg, radToDeg(estimate.pose.yaw_rad));
  QCOMPARE(d.covariance[0], 0.01);    // the filter's, not the solver's 4.0
  QCOMPARE(d.covariance[5], 0.002);
  QCOMPARE(d.covariance[30], 0.0);
  QCOMPARE(d.n_leds, 3u);
  QCOMPARE(d.identity_confidence, 0.7);  // the least
  QVERIFY(d.ambiguous);                  // the solver's flag
}

void TestPoseDatagram::fromFrameResultSolverOnly() {
  FrameResult result;
  result.state = TrackerState::Tracking;
  PoseSolution measurement;
  measurement.valid = true;
  measurement.pose.position_m = {9.0, 1.0, 0.5};
  result.measurement = measurement;  // no covariance
  result.identities = {{0, 0, 0.9, "layout", false}, {1, 1, 0.95, "layout", true}};
  const PoseDatagram d = poseDatagramFrom(result, 0);
  QCOMPARE(toString(d.pose_source), toString(PoseSource::Solver));
  QVERIFY(d.pose_valid);
  QCOMPARE(d.x_m, 9.0);
  QVERIFY(std::isnan(d.covariance[0]) && std::isnan(d.covariance[35]));
  QVERIFY(d.ambiguous);  // an identity's flag
  QCOMPARE(d.identity_confidence, 0.9);
}

void TestPoseDatagram::fromFrameResultWithoutPose() {
  FrameResult result;
  result.state = TrackerState::Lost;
  result.single_frame = false;
  PoseEstimate coasting;
  coasting.valid = false;
  result.estimate = coasting;
  const PoseDatagram d = poseDatagramFrom(result, 0);
  QCOMPARE(toString(d.state), toString(TrackerState::Lost));
  QCOMPARE(toString(d.pose_source), toString(PoseSource::None));
  QVERIFY(!d.pose_valid && !d.homing_only && !d.ambiguous);
  QVERIFY(std::isnan(d.x_m) && std::isnan(d.yaw_deg) && std::isnan(d.range_m));
  QVERIFY(std::isnan(d.covariance[0]));
  QCOMPARE(d.n_leds, 0u);
  QVERIFY(std::isnan(d.identity_confidence));
}

void TestPoseDatagram::fromFrameResultHoming() {
  FrameResult result;
  result.single_frame = true;
  PoseSolution measurement;
  measurement.valid = true;
  measurement.homing_only = true;
  measurement.bearing_rad = degToRad(-4.0);
  measurement.elevation_rad = degToRad(2.0);
  result.measurement = measurement;
  const PoseDatagram d = poseDatagramFrom(result, 0);
  QVERIFY(d.homing_only && !d.pose_valid && d.single_frame);
  QCOMPARE(toString(d.pose_source), toString(PoseSource::Solver));
  QCOMPARE(d.bearing_deg, -4.0);
  QCOMPARE(d.elevation_deg, 2.0);
  QVERIFY(std::isnan(d.x_m));
}

void TestPoseDatagram::binaryRefusals_data() {
  QTest::addColumn<QByteArray>("bytes");
  QTest::addColumn<QString>("reason");
  const QByteArray good = encodePoseDatagramBinary(tracking());
  QByteArray magic = good;
  magic[3] = 'X';
  QByteArray version = good;
  version[4] = 2;
  QByteArray declared = good;
  declared[6] = static_cast<char>(400 & 0xff);
  QByteArray state = good;
  state[32] = 9;
  QByteArray source = good;
  source[33] = 3;
  QTest::newRow("wrong magic") << magic << "wrong magic";
  QTest::newRow("unknown version") << version << "unknown version 2";
  QTest::newRow("too short") << good.left(200) << "wrong size: 200 bytes";
  QTest::newRow("too long") << good + QByteArray(4, '\0') << "wrong size: 412 bytes";
  QTest::newRow("header only") << good.left(6) << "too short";
  QTest::newRow("declared size") << declared << "400 declared";
  QTest::newRow("unknown state") << state << "unknown tracker state 9";
  QTest::newRow("unknown source") << source << "unknown pose source 3";
}

void TestPoseDatagram::binaryRefusals() {
  QFETCH(QByteArray, bytes);
  QFETCH(QString, reason);
  const auto decoded = decodePoseDatagramBinary(bytes);
  QVERIFY(!decoded);
  QVERIFY2(QString::fromStdString(decoded.error()).contains(reason), decoded.error().c_str());
}

void TestPoseDatagram::jsonRefusals_data() {
  QTest::addColumn<QByteArray>("bytes");
  QTest::addColumn<QString>("reason");
  QJsonObject version = jsonOf(tracking());
  version["version"] = 2;
  QJsonObject format = jsonOf(tracking());
  format["format"] = "something-else";
  QJsonObject state = jsonOf(tracking());
  state["state"] = "Docked";
  QJsonObject source = jsonOf(tracking());
  source["pose_source"] = "guess";
  QJsonObject mistyped = jsonOf(tracking());
  mistyped["x_m"] = "seven";
  QJsonObject fraction = jsonOf(tracking());
  fraction["frame_sequence"] = 1.5;
  QJsonObject negative = jsonOf(tracking());
  negative["n_leds"] = -1;
  QJsonObject flag = jsonOf(tracking());
  flag["pose_valid"] = 1;
  QJsonObject covariance = jsonOf(tracking());
  covariance["covariance"] = QJsonArray{1.0, 2.0};
  QTest::newRow("malformed") << encodePoseDatagramJson(tracking()).chopped(5) << "malformed JSON";
  QTest::newRow("not an object") << QByteArray("[1, 2]") << "not an object";
  QTest::newRow("unknown version") << jsonBytes(version) << "unknown version 2";
  QTest::newRow("other format") << jsonBytes(format) << "format 'something-else'";
  QTest::newRow("unknown state") << jsonBytes(state) << "'state'";
  QTest::newRow("unknown source") << jsonBytes(source) << "'pose_source'";
  QTest::newRow("mistyped number") << jsonBytes(mistyped) << "'x_m' must be a number or null";
  QTest::newRow("fractional integer") << jsonBytes(fraction) << "'frame_sequence' must be a whole number";
  QTest::newRow("negative count") << jsonBytes(negative) << "'n_leds'";
  QTest::newRow("number for a flag") << jsonBytes(flag) << "'pose_valid' must be true or false";
  QTest::newRow("short covariance") << jsonBytes(covariance) << "'covariance'";
}

void TestPoseDatagram::jsonRefusals() {
  QFETCH(QByteArray, bytes);
  QFETCH(QString, reason);
  const auto decoded = decodePoseDatagramJson(bytes);
  QVERIFY(!decoded);
  QVERIFY2(QString::fromStdString(decoded.error()).contains(reason), decoded.error().c_str());
}

void TestPoseDatagram::everyJsonFieldIsRequired_data() {
  QTest::addColumn<QString>("field");
  for (const QString& key : jsonOf(tracking()).keys()) QTest::newRow(qPrintable(key)) << key;
}

void TestPoseDatagram::everyJsonFieldIsRequired() {
  QFETCH(QString, field);
  QJsonObject json = jsonOf(tracking());
  json.remove(field);
  const auto decoded = decodePoseDatagramJson(jsonBytes(json));
  QVERIFY(!decoded);
  QVERIFY2(QString::fromStdString(decoded.error()).contains("missing field '" + field + "'"), decoded.error().c_str());
}

void TestPoseDatagram::neitherEncodingIsRefused() {
  for (const QByteArray& bytes : {QByteArray(), QByteArray("hello"), QByteArray("DSP"), QByteArray(408, '\0')}) {
    const auto decoded = decodePoseDatagram(bytes);
    QVERIFY(!decoded);
    QVERIFY2(QString::fromStdString(decoded.error()).contains("neither binary"), decoded.error().c_str());
  }
}

QTEST_GUILESS_MAIN(TestPoseDatagram)
#include "tst_pose_datagram.moc"
