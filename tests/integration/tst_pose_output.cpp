// Pose outputs in whole pipelines: `outputs: ["udp"]` in a configuration sends a datagram for
// every simulator frame, decoded here and compared with the frame's result; unknown output ids
// are refused; and `docksight-cli process --output udp` with `docksight-cli listen` beside it,
// as a user runs them.
#include <QtTest>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include "docksight/cli_options.hpp"
#include "docksight/io/pose_datagram.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "shipped_configuration.hpp"
#include "udp_receiver.hpp"

using namespace docksight::core;

namespace {

using Receiver = docksight::fixtures::UdpReceiver;

bool sameOrBothNan(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

class TestPoseOutput final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void pipelineSendsEveryFrame_data();
  void pipelineSendsEveryFrame();
  void outputParametersAreLiveParameters();
  void unknownOutputIsRefused();
  void outputsInTheConfigurationFile_data();
  void outputsInTheConfigurationFile();
  void outputOptionIsChecked_data();
  void outputOptionIsChecked();
  void processToListen_data();
  void processToListen();
  void listenReportsUndecodableDatagrams();

 private:
  std::unique_ptr<PluginRegistry> registry_;
};

void TestPoseOutput::initTestCase() {
  registry_ = std::make_unique<PluginRegistry>(PluginContext{DOCKSIGHT_RESOURCE_DIR, {}});
  registry_->loadDirectory(PluginRegistry::defaultPluginDirectory());
  QVERIFY(registry_->find(PluginKind::Output, "udp"));
  QVERIFY(registry_->find(PluginKind::Source, "simulator"));
}

void TestPoseOutput::pipelineSendsEveryFrame_data() {
  QTest::addColumn<QString>("format");
  QTest::newRow("json") << "json";
  QTest::newRow("binary") << "binary";
}

void TestPoseOutput::pipelineSendsEveryFrame() {
  QFETCH(QString, format);
  Receiver receiver;
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.source = "simulator";
  configuration.outputs = {"udp"};
  configuration.parameters["simulator"] = QJsonObject{{"scenario", "docking"}};
  configuration.parameters["udp"] = QJsonObject{{"port", receiver.port()}, {"format", format}};
  auto pipeline = Pipeline::create(*registry_, configuration);
  QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
  QCOMPARE(pipeline.value()->outputIds(), std::vector<std::string>{"udp"});
  constexpr int kFrames = 12;
  int with_pose = 0;
  for (int i = 0; i < kFrames; ++i) {
    auto result = pipeline.value()->step();
    QVERIFY2(result, result.isOk() ? "" : result.error().c_str());
    const bool timed = std::any_of(result->timings.begin(), result->timings.end(),
                                   [](const StageTiming& t) { return t.stage == "output"; });
    QVERIFY(timed);
    const auto decoded = decodePoseDatagram(receiver.receive());
    QVERIFY2(decoded, decoded.isOk() ? "" : decoded.error().c_str());
    const PoseDatagram expected = poseDatagramFrom(result.value(), decoded->send_time_ns);
    QCOMPARE(decoded->sequence, result->sequence);
    QCOMPARE(decoded->frame_timestamp_ns, result->timestamp_ns);
    QCOMPARE(toString(decoded->state), toString(result->state));
    QCOMPARE(decoded->pose_valid, result->bestPose().has_value());
    QCOMPARE(toString(decoded->pose_source), toString(expected.pose_source));
    QCOMPARE(decoded->n_leds, static_cast<std::uint32_t>(result->identifiedLedCount()));
    QVERIFY(sameOrBothNan(decoded->x_m, expected.x_m));
    QVERIFY(sameOrBothNan(decoded->range_m, expected.range_m));
    QVERIFY(sameOrBothNan(decoded->yaw_deg, expected.yaw_deg));
    QVERIFY(sameOrBothNan(decoded->covariance[0], expected.covariance[0]));
    QVERIFY(sameOrBothNan(decoded->identity_confidence, expected.identity_confidence));
    if (decoded->pose_valid) ++with_pose;
  }
  const auto counters = pipeline.value()->outputCounters();
  QCOMPARE(counters.size(), std::size_t{1});
  QCOMPARE(counters[0].sent, std::uint64_t{kFrames});
  qInfo("%d of %d frames carried a pose", with_pose, kFrames);
}

void TestPoseOutput::outputParametersAreLiveParameters() {
  Receiver first;
  Receiver second;
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.source = "simulator";
  configuration.outputs = {"udp"};
  configuration.parameters["udp"] = QJsonObject{{"port", first.port()}};
  auto pipeline = Pipeline::create(*registry_, configuration);
  QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
  const auto owners = pipeline.value()->parameterOwners();
  QVERIFY(std::find(owners.begin(), owners.end(), "udp") != owners.end());
  QVERIFY(pipeline.value()->step());
  QVERIFY(!first.receive().isEmpty());
  QVERIFY(pipeline.value()->setParameter("udp", "port", ParameterValue(static_cast<std::int64_t>(second.port()))));
  QVERIFY(pipeline.value()->step());
  QVERIFY(!second.receive().isEmpty());
  const Status refused = pipeline.value()->setParameter("udp", "host", ParameterValue(std::string("no-such-host.invalid")));
  QVERIFY(!refused);
  QVERIFY2(QString::fromStdString(refused.message()).contains("host"), refused.message().c_str());
  QCOMPARE(pipeline.value()->valuesOf("udp").getString("host", ""), std::string("127.0.0.1"));
}

void TestPoseOutput::unknownOutputIsRefused() {
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.source = "simulator";
  configuration.outputs = {"carrier-pigeon"};
  auto pipeline = Pipeline::create(*registry_, configuration);
  QVERIFY(!pipeline);
  QVERIFY2(QString::fromStdString(pipeline.error()).contains("no output plugin 'carrier-pigeon' (available: udp"),
           pipeline.error().c_str());
}

void TestPoseOutput::outputsInTheConfigurationFile_data() {
  QTest::addColumn<QByteArray>("json");
  QTest::addColumn<QString>("error");  // empty: accepted
  QTest::addColumn<QStringList>("outputs");
  QTest::newRow("one") << QByteArray(R"({"outputs": ["udp"]})") << "" << QStringList{"udp"};
  QTest::newRow("none") << QByteArray(R"({"outputs": []})") << "" << QStringList{};
  QTest::newRow("not an array") << QByteArray(R"({"outputs": "udp"})") << "'outputs'" << QStringList{};
  QTest::newRow("not ids") << QByteArray(R"({"outputs": [3]})") << "'outputs'" << QStringList{};
  QTest::newRow("twice") << QByteArray(R"({"outputs": ["udp", "udp"]})") << "'udp' twice" << QStringList{};
}

void TestPoseOutput::outputsInTheConfigurationFile() {
  QFETCH(QByteArray, json);
  QFETCH(QString, error);
  QFETCH(QStringList, outputs);
  auto configuration = configurationFromJson(QJsonDocument::fromJson(json).object(), "test.json", "");
  if (!error.isEmpty()) {
    QVERIFY(!configuration);
    QVERIFY2(QString::fromStdString(configuration.error()).contains(error), configuration.error().c_str());
    return;
  }
  QVERIFY2(configuration, configuration.isOk() ? "" : configuration.error().c_str());
  QStringList ids;
  for (const auto& id : configuration->outputs) ids << QString::fromStdString(id);
  QCOMPARE(ids, outputs);
  // Saved and read back, the list stays.
  auto again = configurationFromJson(configurationToJson(configuration.value()), "saved.json", "");
  QVERIFY(again);
  QCOMPARE(again->outputs, configuration->outputs);
}

void TestPoseOutput::outputOptionIsChecked_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("error");
  QTest::addColumn<QStringList>("outputs");
  QTest::newRow("one") << QStringList{"--output", "udp"} << "" << QStringList{"udp"};
  QTest::newRow("two") << QStringList{"--output", "udp", "--output", "log"} << "" << QStringList{"udp", "log"};
  QTest::newRow("none") << QStringList{"--output", "none"} << "" << QStringList{};
  QTest::newRow("twice") << QStringList{"--output", "udp", "--output", "udp"} << "twice" << QStringList{};
  QTest::newRow("not an id") << QStringList{"--output", "UDP!"} << "not an output plugin id" << QStringList{};
  QTest::newRow("none with another") << QStringList{"--output", "none", "--output", "udp"} << "none alone"
                                     << QStringList{};
}

void TestPoseOutput::outputOptionIsChecked() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, error);
  QFETCH(QStringList, outputs);
  QCommandLineParser parser;
  addPipelineOptions(parser);
  QVERIFY(parser.parse(QStringList{"docksight-cli process"} + arguments));
  auto overrides = pipelineOverridesFrom(parser);
  if (!error.isEmpty()) {
    QVERIFY(!overrides);
    QVERIFY2(QString::fromStdString(overrides.error()).contains(error), overrides.error().c_str());
    return;
  }
  QVERIFY(overrides);
  QVERIFY(overrides->outputs.has_value());
  QStringList ids;
  for (const auto& id : *overrides->outputs) ids << QString::fromStdString(id);
  QCOMPARE(ids, outputs);
}

void TestPoseOutput::processToListen_data() {
  QTest::addColumn<QString>("format");
  QTest::newRow("json") << "json";
  QTest::newRow("binary") << "binary";
}

// The two programs as a user runs them: listen on a free port (0; it names the port it got),
// then process sending there.
void TestPoseOutput::processToListen() {
  QFETCH(QString, format);
  constexpr int kFrames = 20;
  QProcess listen;
  listen.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
               {"listen", "--host", "127.0.0.1", "--port", "0", "--count", QString::number(kFrames), "--timeout-s",
                "60", "--json"});
  QVERIFY(listen.waitForStarted(10000));
  // "listen: listening on 127.0.0.1:PORT" once the socket is bound.
  QByteArray banner;
  listen.setReadChannel(QProcess::StandardError);
  while (!banner.contains('\n') && listen.waitForReadyRead(20000)) banner += listen.readAllStandardError();
  const auto match = QRegularExpression("listening on 127\\.0\\.0\\.1:(\\d+)").match(QString::fromUtf8(banner));
  QVERIFY2(match.hasMatch(), banner.constData());
  const QString port = match.captured(1);

  QTemporaryDir work;
  QProcess process;
  process.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
                {"process", "--source", "simulator", "--scenario", "docking", "--frames", QString::number(kFrames),
                 "--output", "udp", "--set", "udp.port=" + port, "--set", "udp.format=" + format, "--out", work.filePath("results.csv")});
  QVERIFY(process.waitForFinished(120000));
  const QByteArray process_err = process.readAllStandardError();
  QVERIFY2(process.exitCode() == 0, process_err.constData());
  QVERIFY2(process_err.contains("output udp: 20 sent, 0 dropped, 0 failed"), process_err.constData());

  QVERIFY(listen.waitForFinished(60000));
  QVERIFY2(listen.exitCode() == 0, listen.readAllStandardError().constData());
  const QList<QByteArray> lines = listen.readAllStandardOutput().trimmed().split('\n');
  QCOMPARE(lines.size(), kFrames);
  std::uint64_t previous = 0;
  for (int i = 0; i < lines.size(); ++i) {
    const auto decoded = decodePoseDatagramJson(lines[i]);
    QVERIFY2(decoded, decoded.isOk() ? "" : decoded.error().c_str());
    if (i > 0) QVERIFY(decoded->sequence > previous);
    previous = decoded->sequence;
    QVERIFY(decoded->send_time_ns > 0);
  }
}

void TestPoseOutput::listenReportsUndecodableDatagrams() {
  QProcess listen;
  listen.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
               {"listen", "--host", "127.0.0.1", "--port", "0", "--count", "1", "--timeout-s", "30"});
  QVERIFY(listen.waitForStarted(10000));
  QByteArray banner;
  listen.setReadChannel(QProcess::StandardError);
  while (!banner.contains('\n') && listen.waitForReadyRead(20000)) banner += listen.readAllStandardError();
  const auto match = QRegularExpression("listening on 127\\.0\\.0\\.1:(\\d+)").match(QString::fromUtf8(banner));
  QVERIFY2(match.hasMatch(), banner.constData());
  const int port = match.captured(1).toInt();

  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const auto send = [&](const QByteArray& bytes) {
    ::sendto(fd, bytes.constData(), static_cast<std::size_t>(bytes.size()), 0, reinterpret_cast<sockaddr*>(&address),
             sizeof address);
  };
  PoseDatagram datagram;
  datagram.sequence = 77;
  QByteArray wrong_version = encodePoseDatagramBinary(datagram);
  wrong_version[4] = 9;
  send("garbage");
  send(wrong_version);
  send(encodePoseDatagramBinary(datagram));
  ::close(fd);
  QVERIFY(listen.waitForFinished(30000));
  const QByteArray err = banner + listen.readAllStandardError();
  QCOMPARE(listen.exitCode(), 0);
  QVERIFY2(err.contains("undecodable datagram (7 bytes): pose datagram: neither binary"), err.constData());
  QVERIFY2(err.contains("unknown version 9"), err.constData());
  QVERIFY2(listen.readAllStandardOutput().startsWith("frame 77 "), err.constData());
}

QTEST_GUILESS_MAIN(TestPoseOutput)
#include "tst_pose_output.moc"
