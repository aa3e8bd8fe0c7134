// The "udp" output (plugins/outputs/udp): a datagram per frame to a receiver on 127.0.0.1 with
// every field as the FrameResult had it, in either encoding; a receiver that is absent costs
// nothing (every publish returns, the pipeline sees no error, the datagrams are counted); an
// address that cannot work is refused naming the parameter.
#include <QtTest>

#include <cmath>

#include "docksight/io/pose_datagram.hpp"
#include "docksight/units.hpp"
#include "udp_output.hpp"
#include "udp_receiver.hpp"

using namespace docksight;
using plugins::udp::UdpPoseOutput;

namespace {

using Receiver = docksight::fixtures::UdpReceiver;

core::ParameterSet parametersFor(int port, const std::string& format, int every_nth_frame = 1) {
  core::ParameterSet values = core::defaults(plugins::udp::udpOutputParameterBinder().schema());
  values.set("port", core::ParameterValue(static_cast<std::int64_t>(port)));
  values.set("format", core::ParameterValue(format));
  values.set("every_nth_frame", core::ParameterValue(static_cast<std::int64_t>(every_nth_frame)));
  return values;
}

core::FrameResult trackingResult() {
  core::FrameResult result;
  result.sequence = 314;
  result.timestamp_ns = 31'400'000'000;
  result.state = core::TrackerState::Tracking;
  core::PoseSolution measurement;
  measurement.valid = true;
  measurement.pose.position_m = {7.0, 0.1, 0.2};
  measurement.covariance = core::Matrix6d::Identity();
  result.measurement = measurement;
  core::PoseEstimate estimate;
  estimate.valid = true;
  estimate.pose.position_m = {6.5, -0.4, 0.3};
  estimate.pose.roll_rad = core::degToRad(4.0);
  estimate.pose.pitch_rad = core::degToRad(-2.0);
  estimate.pose.yaw_rad = core::degToRad(-175.0);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) estimate.covariance(r, c) = 1e-3 * (r == c ? 2.0 : 0.1 * (r + 1) * (c + 1));
  result.estimate = estimate;
  result.identities = {{0, 0, 0.8, "layout", false}, {1, 1, 0.65, "layout", false}, {2, 3, 0.9, "layout", true},
                       {3, 4, 0.99, "layout", false}};
  return result;
}

}  // namespace

class TestUdpOutput final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void sendsEveryFieldOfTheFrame_data();
  void sendsEveryFieldOfTheFrame();
  void sendsFramesWithoutAPose();
  void absentReceiverCostsNothing_data();
  void absentReceiverCostsNothing();
  void everyNthFrame();
  void badAddressesAreRefusedByName_data();
  void badAddressesAreRefusedByName();
  void closedOutputSendsNothing();
  void reconfiguredWhileOpen();
};

void TestUdpOutput::sendsEveryFieldOfTheFrame_data() {
  QTest::addColumn<QString>("format");
  QTest::newRow("json") << "json";
  QTest::newRow("binary") << "binary";
}

void TestUdpOutput::sendsEveryFieldOfTheFrame() {
  QFETCH(QString, format);
  Receiver receiver;
  UdpPoseOutput output;
  QVERIFY(output.configure(parametersFor(receiver.port(), format.toStdString())));
  QVERIFY(output.open());
  const core::FrameResult result = trackingResult();
  const std::int64_t before_ns = core::systemTimeNs();
  output.publish(result);
  const std::int64_t after_ns = core::systemTimeNs();
  const QByteArray bytes = receiver.receive();
  QVERIFY(!bytes.isEmpty());
  QCOMPARE(bytes.startsWith("DSPD"), format == "binary");
  const auto decoded = core::decodePoseDatagram(bytes);
  QVERIFY2(decoded, decoded.isOk() ? "" : decoded.error().c_str());
  const core::PoseDatagram& d = decoded.value();
  const core::Pose& pose = result.estimate->pose;
  QCOMPARE(d.version, core::kPoseDatagramVersion);
  QCOMPARE(d.frame_timestamp_ns, result.timestamp_ns);
  QVERIFY(d.send_time_ns >= before_ns && d.send_time_ns <= after_ns);
  QCOMPARE(d.sequence, result.sequence);
  QCOMPARE(core::toString(d.state), core::toString(core::TrackerState::Tracking));
  QVERIFY(!d.single_frame);
  QVERIFY(d.pose_valid);
  QVERIFY(!d.homing_only);
  QCOMPARE(core::toString(d.pose_source), core::toString(core::PoseSource::Filter));
  QCOMPARE(d.x_m, pose.position_m.x());
  QCOMPARE(d.y_m, pose.position_m.y());
  QCOMPARE(d.z_m, pose.position_m.z());
  QCOMPARE(d.range_m, pose.range_m());
  QCOMPARE(d.bearing_deg, core::radToDeg(pose.bearing_rad()));
  QCOMPARE(d.elevation_deg, core::radToDeg(pose.elevation_rad()));
  QCOMPARE(d.roll_deg, core::radToDeg(pose.roll_rad));
  QCOMPARE(d.pitch_deg, core::radToDeg(pose.pitch_rad));
  QCOMPARE(d.yaw_deg, core::radToDeg(pose.yaw_rad));
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) QCOMPARE(d.covariance[static_cast<std::size_t>(r * 6 + c)], result.estimate->covariance(r, c));
  QCOMPARE(d.n_leds, 4u);
  QCOMPARE(d.identity_confidence, 0.65);
  QVERIFY(d.ambiguous);  // LED 3's identity is ambiguous
  const core::OutputCounters counters = output.counters();
  QCOMPARE(counters.sent, std::uint64_t{1});
  QCOMPARE(counters.dropped + counters.failed + counters.skipped, std::uint64_t{0});
}

void TestUdpOutput::sendsFramesWithoutAPose() {
  Receiver receiver;
  UdpPoseOutput output;
  QVERIFY(output.configure(parametersFor(receiver.port(), "binary")));
  QVERIFY(output.open());
  core::FrameResult result;
  result.sequence = 2;
  result.state = core::TrackerState::Acquiring;
  output.publish(result);
  const auto decoded = core::decodePoseDatagram(receiver.receive());
  QVERIFY(decoded);
  QCOMPARE(decoded->sequence, std::uint64_t{2});
  QCOMPARE(core::toString(decoded->state), core::toString(core::TrackerState::Acquiring));
  QVERIFY(!decoded->pose_valid);
  QVERIFY(std::isnan(decoded->x_m));
}

void TestUdpOutput::absentReceiverCostsNothing_data() {
  QTest::addColumn<QString>("format");
  QTest::newRow("json") << "json";
  QTest::newRow("binary") << "binary";
}

// A port that was bound and closed again: nobody listens there, the kernel answers with port
// unreachable. No timing is asserted (bench_pose_output measures the cost); what matters is that
// every call returns and every datagram is accounted for.
void TestUdpOutput::absentReceiverCostsNothing() {
  QFETCH(QString, format);
  int closed_port = 0;
  {
    Receiver gone;
    closed_port = gone.port();
  }
  UdpPoseOutput output;
  QVERIFY(output.configure(parametersFor(closed_port, format.toStdString())));
  QVERIFY(output.open());
  const core::FrameResult result = trackingResult();
  constexpr std::uint64_t kPublishes = 5000;
  for (std::uint64_t i = 0; i < kPublishes; ++i) output.publish(result);
  const core::OutputCounters counters = output.counters();
  QCOMPARE(counters.sent + counters.dropped, kPublishes);
  QCOMPARE(counters.failed, std::uint64_t{0});
  QCOMPARE(counters.skipped, std::uint64_t{0});
}

void TestUdpOutput::everyNthFrame() {
  Receiver receiver;
  UdpPoseOutput output;
  QVERIFY(output.configure(parametersFor(receiver.port(), "json", 3)));
  QVERIFY(output.open());
  core::FrameResult result;
  for (std::uint64_t i = 0; i < 7; ++i) {
    result.sequence = i;
    output.publish(result);
  }
  std::vector<std::uint64_t> received;
  for (QByteArray bytes = receiver.receive(2000); !bytes.isEmpty(); bytes = receiver.receive(200)) {
    const auto decoded = core::decodePoseDatagram(bytes);
    QVERIFY(decoded);
    received.push_back(decoded->sequence);
  }
  QCOMPARE(received, (std::vector<std::uint64_t>{0, 3, 6}));
  QCOMPARE(output.counters().sent, std::uint64_t{3});
  QCOMPARE(output.counters().skipped, std::uint64_t{4});
}

void TestUdpOutput::badAddressesAreRefusedByName_data() {
  QTest::addColumn<QString>("host");
  QTest::addColumn<int>("port");
  QTest::addColumn<QString>("reason");
  QTest::newRow("unresolvable host") << "no-such-host.invalid" << 47001 << "host 'no-such-host.invalid' cannot be resolved";
  QTest::newRow("empty host") << "" << 47001 << "host is empty";
  QTest::newRow("port zero") << "127.0.0.1" << 0 << "port";
  QTest::newRow("port too large") << "127.0.0.1" << 70000 << "port";
}

void TestUdpOutput::badAddressesAreRefusedByName() {
  QFETCH(QString, host);
  QFETCH(int, port);
  QFETCH(QString, reason);
  UdpPoseOutput output;
  core::ParameterSet values = parametersFor(47001, "json");
  values.set("host", core::ParameterValue(host.toStdString()));
  values.set("port", core::ParameterValue(static_cast<std::int64_t>(port)));
  const core::Status status = output.configure(values);
  QVERIFY(!status);
  QVERIFY2(QString::fromStdString(status.message()).contains(reason), status.message().c_str());
  QVERIFY2(QString::fromStdString(status.message()).startsWith("udp: "), status.message().c_str());
  QCOMPARE(output.settings().port, 47001);  // nothing half-applied
}

void TestUdpOutput::closedOutputSendsNothing() {
  Receiver receiver;
  UdpPoseOutput output;
  QVERIFY(output.configure(parametersFor(receiver.port(), "json")));
  output.publish(trackingResult());  // before open
  QVERIFY(output.open());
  output.close();
  output.publish(trackingResult());  // after close
  QVERIFY(receiver.receive(300).isEmpty());
  QCOMPARE(output.counters().sent, std::uint64_t{0});
}

void TestUdpOutput::reconfiguredWhileOpen() {
  Receiver first;
  Receiver second;
  UdpPoseOutput output;
  QVERIFY(output.configure(parametersFor(first.port(), "json")));
  QVERIFY(output.open());
  output.publish(trackingResult());
  QVERIFY(!first.receive().isEmpty());
  QVERIFY(output.configure(parametersFor(second.port(), "binary")));
  output.publish(trackingResult());
  QVERIFY(second.receive().startsWith("DSPD"));
}

QTEST_GUILESS_MAIN(TestUdpOutput)
#include "tst_udp_output.moc"
