// The registry validates metadata before instantiating, lists bad plugins with the reason,
// and creates working instances through factories.
#include <QtTest>

#include <QJsonDocument>
#include <QJsonObject>
#include <opencv2/core.hpp>

#include "docksight/config.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;

namespace {

QString rejectionFor(const PluginRegistry& registry, const QString& library) {
  for (const auto& r : registry.rejected())
    if (QString::fromStdString(r.path).endsWith(library)) return QString::fromStdString(r.reason);
  return {};
}

QJsonObject qtMetadata(const char* iid, const QByteArray& meta) {
  return QJsonObject{{"IID", iid}, {"MetaData", QJsonDocument::fromJson(meta).object()}};
}

}  // namespace

class TestPluginRegistry final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void loadsTheGoodFixture();
  void rejectsBadFixtures_data();
  void rejectsBadFixtures();
  void createsWorkingInstances();
  void unknownIdsAreErrors();
  void metadataChecks_data();
  void metadataChecks();
  void hintChecks_data();
  void hintChecks();
  void outputKindDeclaresItsInterface();
  void metadataOnlyParameterReachesEveryHost();
  void missingDirectoryIsReported();
  void defaultDirectoryIsBesideTheExecutable();
};

void TestPluginRegistry::loadsTheGoodFixture() {
  PluginRegistry registry(PluginContext{});
  registry.loadDirectory(DOCKSIGHT_FIXTURE_PLUGIN_DIR);
  QCOMPARE(registry.plugins().size(), std::size_t{1});
  const PluginInfo& info = registry.plugins().front();
  QCOMPARE(info.id, std::string("fixture-brightest"));
  QVERIFY(info.kind == PluginKind::Detector);
  QCOMPARE(info.version, std::string("1.2.3"));
  QCOMPARE(info.schema.size(), std::size_t{2});
  QCOMPARE(info.schema[0].name, std::string("min_peak"));
  QCOMPARE(info.label(), std::string("Brightest pixel"));
  QCOMPARE(info.hints.colour, std::string("#ff00ff"));
  QVERIFY(QString::fromStdString(info.path).endsWith("libfixture_good.so"));
}

void TestPluginRegistry::rejectsBadFixtures_data() {
  QTest::addColumn<QString>("library");
  QTest::addColumn<QString>("reason");
  QTest::newRow("wrong api version") << "libfixture_wrong_api.so" << "API version 99";
  QTest::newRow("no metadata") << "libfixture_no_metadata.so" << "no DockSight metadata";
  QTest::newRow("duplicate id") << "libfixture_zz_duplicate.so" << "duplicate detector id 'fixture-brightest'";
  QTest::newRow("wrong interface") << "libfixture_wrong_interface.so" << "must declare 'org.docksight.LedDetector/1'";
  QTest::newRow("not a plugin") << "libfixture_not_a_plugin.so" << "not a Qt plugin";
}

void TestPluginRegistry::rejectsBadFixtures() {
  QFETCH(QString, library);
  QFETCH(QString, reason);
  PluginRegistry registry(PluginContext{});
  registry.loadDirectory(DOCKSIGHT_FIXTURE_PLUGIN_DIR);
  const QString found = rejectionFor(registry, library);
  QVERIFY2(found.contains(reason), qPrintable(library + ": '" + found + "'"));
}

void TestPluginRegistry::createsWorkingInstances() {
  PluginRegistry registry(PluginContext{});
  registry.loadDirectory(DOCKSIGHT_FIXTURE_PLUGIN_DIR);
  auto first = registry.createDetector("fixture-brightest");
  auto second = registry.createDetector("fixture-brightest");
  QVERIFY2(first, first.isOk() ? "" : first.error().c_str());
  QVERIFY(second);
  QVERIFY(first.value().get() != second.value().get());  // a factory, not a singleton

  Frame frame;
  frame.image = cv::Mat::zeros(20, 30, CV_8UC1);
  frame.image.at<std::uint8_t>(7, 11) = 200;
  DetectorInput input;
  input.frame = &frame;
  auto detections = first.value()->detect(input);
  QVERIFY(detections);
  QCOMPARE(detections->size(), std::size_t{1});
  QCOMPARE(detections->front().centroid_px, cv::Point2d(11, 7));

  ParameterSet parameters;
  parameters.set("min_peak", 250.0);
  QVERIFY(first.value()->setParameters(parameters));
  QVERIFY(first.value()->detect(input)->empty());
}

void TestPluginRegistry::unknownIdsAreErrors() {
  PluginRegistry registry(PluginContext{});
  registry.loadDirectory(DOCKSIGHT_FIXTURE_PLUGIN_DIR);
  const auto solver = registry.createSolver("fixture-brightest");  // exists, but not a solver
  QVERIFY(!solver);
  QVERIFY(QString::fromStdString(solver.error()).contains("no solver plugin"));
  QVERIFY(!registry.createSource("nothing"));
}

void TestPluginRegistry::metadataChecks_data() {
  QTest::addColumn<QByteArray>("meta");
  QTest::addColumn<QString>("reason");
  const QByteArray tail = R"(, "version": "1.0.0", "api_version": 2, "description": "d")";
  QTest::newRow("good") << QByteArray(R"({"id": "ok", "kind": "solver")" + tail + "}") << "";
  QTest::newRow("bad id") << QByteArray(R"({"id": "Bad Id", "kind": "solver")" + tail + "}") << "'id'";
  QTest::newRow("bad kind") << QByteArray(R"({"id": "ok", "kind": "widget")" + tail + "}") << "'kind'";
  QTest::newRow("bad version") << QByteArray(R"({"id": "ok", "kind": "solver", "version": "one", "api_version": 2, "description": "d"})") << "'version'";
  QTest::newRow("no description") << QByteArray(R"({"id": "ok", "kind": "solver", "version": "1.0.0", "api_version": 2})") << "'description'";
  QTest::newRow("bad schema") << QByteArray(R"({"id": "ok", "kind": "solver", "parameters": [{"name": "x"}])" + tail + "}") << "'type'";
  QTest::newRow("unknown key") << QByteArray(R"({"id": "ok", "kind": "solver", "author": "x")" + tail + "}") << "unknown key 'author'";
}

void TestPluginRegistry::metadataChecks() {
  QFETCH(QByteArray, meta);
  QFETCH(QString, reason);
  const auto info = pluginInfoFromMetadata(qtMetadata(DOCKSIGHT_POSE_SOLVER_IID, meta), "x.so");
  if (reason.isEmpty()) {
    QVERIFY2(info, info.isOk() ? "" : info.error().c_str());
    QVERIFY(info->kind == PluginKind::Solver);
  } else {
    QVERIFY(!info);
    QVERIFY2(QString::fromStdString(info.error()).contains(reason), info.error().c_str());
  }
}

void TestPluginRegistry::hintChecks_data() {
  QTest::addColumn<QByteArray>("kind");
  QTest::addColumn<QByteArray>("hints");
  QTest::addColumn<QString>("reason");  // empty: accepted
  QTest::newRow("source input") << QByteArray("source")
                                << QByteArray(R"({"label": "Files", "input": {"parameter": "path", "kind": "directory"}})") << "";
  QTest::newRow("source live, menu, command line")
      << QByteArray("source") << QByteArray(R"({"live": true, "menu_choices": "mode", "command_line": ["mode"]})") << "";
  QTest::newRow("detector colour") << QByteArray("detector") << QByteArray(R"({"colour": "#12abEF"})") << "";
  QTest::newRow("bad colour") << QByteArray("detector") << QByteArray(R"({"colour": "green"})") << "#rrggbb";
  QTest::newRow("colour on a source") << QByteArray("source") << QByteArray(R"({"colour": "#00ff00"})") << "detector plugins only";
  QTest::newRow("input on a detector") << QByteArray("detector")
                                       << QByteArray(R"({"input": {"parameter": "path", "kind": "file"}})") << "source plugins only";
  QTest::newRow("input names no parameter") << QByteArray("source")
                                            << QByteArray(R"({"input": {"parameter": "where", "kind": "file"}})") << "'where'";
  QTest::newRow("input kind") << QByteArray("source") << QByteArray(R"({"input": {"parameter": "path", "kind": "socket"}})")
                              << "\"directory\", \"file\" or \"any\"";
  QTest::newRow("input of any kind") << QByteArray("source")
                                     << QByteArray(R"({"input": {"parameter": "path", "kind": "any"}})") << "";
  QTest::newRow("input directory holding a file")
      << QByteArray("source") << QByteArray(R"({"input": {"parameter": "path", "kind": "directory", "contains": "frames.csv"}})")
      << "";
  QTest::newRow("contains on a file input")
      << QByteArray("source") << QByteArray(R"({"input": {"parameter": "path", "kind": "file", "contains": "a.csv"}})")
      << "'contains' applies to \"kind\": \"directory\" only";
  QTest::newRow("contains a path")
      << QByteArray("source")
      << QByteArray(R"({"input": {"parameter": "path", "kind": "directory", "contains": "frames/0.png"}})")
      << "the name of a file";
  QTest::newRow("contains nothing")
      << QByteArray("source") << QByteArray(R"({"input": {"parameter": "path", "kind": "directory", "contains": ""}})")
      << "the name of a file";
  QTest::newRow("contains a number")
      << QByteArray("source") << QByteArray(R"({"input": {"parameter": "path", "kind": "directory", "contains": 3}})")
      << "the name of a file";
  QTest::newRow("input with an unknown key")
      << QByteArray("source") << QByteArray(R"({"input": {"parameter": "path", "kind": "directory", "glob": "*.png"}})")
      << "must be {";
  QTest::newRow("menu on a string") << QByteArray("source") << QByteArray(R"({"menu_choices": "path"})") << "string parameter";
  QTest::newRow("command line names nothing") << QByteArray("source") << QByteArray(R"({"command_line": ["speed"]})")
                                              << "'speed'";
  QTest::newRow("unknown hint") << QByteArray("source") << QByteArray(R"({"icon": "x.png"})") << "unknown key 'icon'";
  QTest::newRow("not an object") << QByteArray("source") << QByteArray(R"(["live"])") << "must be an object";
}

void TestPluginRegistry::hintChecks() {
  QFETCH(QByteArray, kind);
  QFETCH(QByteArray, hints);
  QFETCH(QString, reason);
  const QByteArray meta = R"({"id": "ok", "kind": ")" + kind + R"(", "version": "1.0.0", "api_version": 2,
      "description": "d", "hints": )" + hints + R"(, "parameters": [
      {"name": "path", "type": "string", "default": ""},
      {"name": "mode", "type": "choice", "default": "a", "choices": ["a", "b"]}]})";
  const char* iid = kind == "source" ? DOCKSIGHT_FRAME_SOURCE_IID : DOCKSIGHT_LED_DETECTOR_IID;
  const auto info = pluginInfoFromMetadata(qtMetadata(iid, meta), "x.so");
  if (reason.isEmpty()) {
    QVERIFY2(info, info.isOk() ? "" : info.error().c_str());
    // What the metadata says is what a host reads back.
    QCOMPARE(QJsonDocument(pluginHintsToJson(info->hints)).toJson(QJsonDocument::Compact),
             QJsonDocument::fromJson(hints).toJson(QJsonDocument::Compact));
  } else {
    QVERIFY(!info);
    QVERIFY2(QString::fromStdString(info.error()).contains(reason), info.error().c_str());
  }
}

// The output kind: its own kind string and interface id, checked like every other kind's.
void TestPluginRegistry::outputKindDeclaresItsInterface() {
  QVERIFY(pluginKindFromString("output") == PluginKind::Output);
  QCOMPARE(toString(PluginKind::Output), std::string("output"));
  QCOMPARE(interfaceIdFor(PluginKind::Output), std::string(DOCKSIGHT_POSE_OUTPUT_IID));
  const QByteArray meta = R"({"id": "sink", "kind": "output", "version": "1.0.0", "api_version": 2, "description": "d"})";
  const auto info = pluginInfoFromMetadata(qtMetadata(DOCKSIGHT_POSE_OUTPUT_IID, meta), "x.so");
  QVERIFY2(info, info.isOk() ? "" : info.error().c_str());
  QVERIFY(info->kind == PluginKind::Output);
  const auto wrong = pluginInfoFromMetadata(qtMetadata(DOCKSIGHT_POSE_FILTER_IID, meta), "x.so");
  QVERIFY(!wrong);
  QVERIFY2(QString::fromStdString(wrong.error()).contains("output plugin must declare 'org.docksight.PoseOutput/1'"),
           wrong.error().c_str());
}

// A parameter written only into a plugin's metadata (the fixture's code never names
// report_gain) is checked by configuration validation, accepted by the stage schedule and
// routed by the pipeline like any other, with no other change.
void TestPluginRegistry::metadataOnlyParameterReachesEveryHost() {
  PluginRegistry registry(PluginContext{});
  registry.loadDirectory(DOCKSIGHT_FIXTURE_PLUGIN_DIR);
  const PluginInfo* info = registry.find(PluginKind::Detector, "fixture-brightest");
  QVERIFY(info);
  QVERIFY(findSpec(info->schema, "report_gain"));

  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.detectors = {"fixture-brightest"};
  configuration.source.clear();
  configuration.solver.clear();
  configuration.parameters["fixture-brightest"] = QJsonObject{{"report_gain", 9.0}};
  const auto refused = ownerValues(configuration, "fixture-brightest", info->schema);
  QVERIFY(!refused);
  QVERIFY2(QString::fromStdString(refused.error()).contains("report_gain"), refused.error().c_str());
  configuration.parameters["fixture-brightest"] = QJsonObject{{"report_gain", 2.5}};
  configuration.schedule = QJsonDocument::fromJson(R"({"by": "separation_px", "stages": [
      {"until": 50, "parameters": {"fixture-brightest.report_gain": 1.5}},
      {"parameters": {"fixture-brightest.report_gain": 3}}]})").object();
  configuration.schedule_from_defaults = false;

  auto detector = registry.createDetector("fixture-brightest");
  QVERIFY(detector);
  PipelineComponents components;
  components.detectors.push_back({"fixture-brightest", std::move(detector).value(), info->schema});
  auto camera = loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
  auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY(camera && uuv);
  components.camera = camera.value();
  components.uuv = uuv.value();
  auto pipeline = Pipeline::fromComponents(std::move(components), configuration);
  QVERIFY2(pipeline, pipeline.isOk() ? "" : pipeline.error().c_str());
  QCOMPARE(pipeline.value()->valuesOf("fixture-brightest").getDouble("report_gain", 0.0), 2.5);
  QVERIFY(pipeline.value()->setParameter("fixture-brightest", "report_gain", 3.5));
  QCOMPARE(pipeline.value()->valuesOf("fixture-brightest").getDouble("report_gain", 0.0), 3.5);
  const Status out_of_range = pipeline.value()->setParameter("fixture-brightest", "report_gain", 40.0);
  QVERIFY(!out_of_range);
  QVERIFY(QString::fromStdString(out_of_range.message()).contains("report_gain"));
  QCOMPARE(pipeline.value()->valuesOf("fixture-brightest").getDouble("report_gain", 0.0), 3.5);

  // The same schedule with a value out of the metadata's range is refused when built.
  configuration.schedule = QJsonDocument::fromJson(R"({"by": "separation_px", "stages": [
      {"parameters": {"fixture-brightest.report_gain": 30}}]})").object();
  PipelineComponents again;
  auto second = registry.createDetector("fixture-brightest");
  QVERIFY(second);
  again.detectors.push_back({"fixture-brightest", std::move(second).value(), info->schema});
  again.camera = camera.value();
  again.uuv = uuv.value();
  const auto bad_schedule = Pipeline::fromComponents(std::move(again), configuration);
  QVERIFY(!bad_schedule);
  QVERIFY2(QString::fromStdString(bad_schedule.error()).contains("fixture-brightest.report_gain"),
           bad_schedule.error().c_str());
}

void TestPluginRegistry::missingDirectoryIsReported() {
  PluginRegistry registry(PluginContext{});
  registry.loadDirectory("/nonexistent/plugins");
  QVERIFY(registry.plugins().empty());
  QCOMPARE(registry.rejected().size(), std::size_t{1});
}

void TestPluginRegistry::defaultDirectoryIsBesideTheExecutable() {
  const QString directory = QString::fromStdString(PluginRegistry::defaultPluginDirectory());
  QCOMPARE(directory, QDir::cleanPath(QCoreApplication::applicationDirPath() + "/../lib/docksight/plugins"));
}

QTEST_GUILESS_MAIN(TestPluginRegistry)
#include "tst_plugin_registry.moc"
