// The configuration file: roles, parameters by owner, relative paths, overrides, and refusal
// of bad input before anything is applied.
#include <QtTest>

#include <QTemporaryDir>

#include "docksight/config.hpp"

using namespace docksight::core;

namespace {

std::string writeText(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  QFile file(dir.filePath(name));
  if (!file.open(QIODevice::WriteOnly)) qFatal("cannot write fixture");
  file.write(text);
  return dir.filePath(name).toStdString();
}

}  // namespace

class TestConfig final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void defaults();
  void fullFile();
  void badFiles_data();
  void badFiles();
  void overridesApplyOnTop();
  void saveAndReload();
  void layersMergeByOwnerAndName();
  void shippedDefaults();
};

void TestConfig::defaults() {
  const auto configuration = resolveConfiguration({});
  QVERIFY(configuration);
  QCOMPARE(configuration->source, std::string("simulator"));
  QCOMPARE(configuration->detectors.size(), std::size_t{2});
  QCOMPARE(configuration->filter, std::string("none"));
}

void TestConfig::fullFile() {
  QTemporaryDir dir;
  const std::string path = writeText(dir, "run.json", R"({
    "source": "sequence", "detectors": ["gradient"], "identifier": "an-identifier", "solver": "opencv-pnp",
    "filter": "a-filter", "camera": "cam/camera.json", "uuv": "/abs/uuv.json",
    "parameters": {"gradient": {"percentile": 99.5}, "tracker": {"lost_timeout_s": 4}},
    "schedule": {"by": "range_m", "stages": []}})");
  const auto configuration = loadConfiguration(path);
  QVERIFY2(configuration, configuration.isOk() ? "" : configuration.error().c_str());
  QCOMPARE(configuration->source, std::string("sequence"));
  QCOMPARE(configuration->detectors, std::vector<std::string>{"gradient"});
  QCOMPARE(configuration->solver, std::string("opencv-pnp"));
  QCOMPARE(configuration->camera_path, dir.filePath("cam/camera.json").toStdString());
  QCOMPARE(configuration->uuv_path, std::string("/abs/uuv.json"));
  QCOMPARE(configuration->parameters.at("gradient").value("percentile").toDouble(), 99.5);
  QVERIFY(!configuration->schedule.isEmpty());
}

void TestConfig::badFiles_data() {
  QTest::addColumn<QByteArray>("json");
  QTest::addColumn<QString>("expected");
  QTest::newRow("unknown key") << QByteArray(R"({"sauce": "simulator"})") << "unknown key 'sauce'";
  QTest::newRow("detectors not array") << QByteArray(R"({"detectors": "threshold"})") << "'detectors'";
  QTest::newRow("empty detectors") << QByteArray(R"({"detectors": []})") << "'detectors'";
  QTest::newRow("parameters not object") << QByteArray(R"({"parameters": [1]})") << "'parameters'";
  QTest::newRow("owner not object") << QByteArray(R"({"parameters": {"threshold": 3}})") << "parameters.threshold";
  QTest::newRow("solver wrong type") << QByteArray(R"({"solver": 3})") << "'solver' must be a string";
  QTest::newRow("truncated") << QByteArray(R"({"solver": "x")") << "not valid JSON";
}

void TestConfig::badFiles() {
  QFETCH(QByteArray, json);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  const std::string path = writeText(dir, "bad.json", json);
  const auto configuration = loadConfiguration(path);
  QVERIFY(!configuration);
  QVERIFY2(QString::fromStdString(configuration.error()).contains(expected), configuration.error().c_str());
  QVERIFY(QString::fromStdString(configuration.error()).contains("bad.json"));
}

void TestConfig::overridesApplyOnTop() {
  QTemporaryDir dir;
  PipelineOverrides overrides;
  overrides.config_path = writeText(dir, "run.json", R"({"solver": "opencv-pnp", "detectors": ["threshold"]})");
  overrides.detectors = std::vector<std::string>{"gradient", "threshold"};
  overrides.filter = "a-filter";
  const auto configuration = resolveConfiguration(overrides);
  QVERIFY(configuration);
  QCOMPARE(configuration->solver, std::string("opencv-pnp"));
  QCOMPARE(configuration->detectors, (std::vector<std::string>{"gradient", "threshold"}));
  QCOMPARE(configuration->filter, std::string("a-filter"));

  overrides.config_path = dir.filePath("missing.json").toStdString();
  QVERIFY(!resolveConfiguration(overrides));
}

void TestConfig::saveAndReload() {
  QTemporaryDir dir;
  Configuration configuration;
  configuration.solver = "homing";
  configuration.parameters["threshold"] = QJsonObject{{"percentile", 99.95}};
  const std::string path = dir.filePath("saved.json").toStdString();
  QVERIFY(saveConfiguration(path, configuration));
  const auto back = loadConfiguration(path);
  QVERIFY(back);
  QCOMPARE(back->solver, std::string("homing"));
  QCOMPARE(back->parameters.at("threshold").value("percentile").toDouble(), 99.95);
}

// A user's file over the defaults: roles and the schedule replace, parameters merge name by
// name; what came from a defaults layer is kept apart, since a pipeline may lack its owner.
void TestConfig::layersMergeByOwnerAndName() {
  QTemporaryDir dir;
  const std::string defaults = writeText(dir, "defaults.json", R"({"source": "simulator", "detectors": ["threshold"],
      "solver": "watt-lsq", "default_models": {"uuv": "models/uuv.json"},
      "parameters": {"tracker": {"gate_px": 20, "min_certainty": 0.3}, "simulator": {"loop": true}},
      "schedule": {"by": "range_m", "stages": []}})");
  const std::string user = writeText(dir, "user.json", R"({"detectors": ["gradient"],
      "parameters": {"tracker": {"gate_px": 30}}, "schedule": {"by": "separation_px", "stages": []}})");
  auto base = loadConfiguration(defaults, {}, ConfigurationLayer::Defaults);
  QVERIFY2(base, base.isOk() ? "" : base.error().c_str());
  QVERIFY(base->schedule_from_defaults);
  QCOMPARE(base->default_uuv_path, dir.filePath("models/uuv.json").toStdString());
  auto layered = loadConfiguration(user, std::move(base).value());
  QVERIFY2(layered, layered.isOk() ? "" : layered.error().c_str());
  QCOMPARE(layered->source, std::string("simulator"));
  QCOMPARE(layered->detectors, std::vector<std::string>{"gradient"});
  QCOMPARE(layered->parameters.at("tracker").value("gate_px").toInt(), 30);
  QCOMPARE(layered->default_parameters.at("tracker").value("min_certainty").toDouble(), 0.3);
  QVERIFY(!layered->schedule_from_defaults);
  QCOMPARE(layered->schedule.value("by").toString(), QStringLiteral("separation_px"));

  // The user's value wins over the default one; schema defaults fill the rest.
  const ParameterSchema tracker{
      ParameterSpec{.name = "gate_px", .type = ParameterType::Double, .default_value = 25.0, .min = 0.0, .max = 100.0,
                    .unit = "px", .help = "", .choices = {}},
      ParameterSpec{.name = "min_certainty", .type = ParameterType::Double, .default_value = 0.35, .min = 0.0,
                    .max = 1.0, .unit = "", .help = "", .choices = {}},
      ParameterSpec{.name = "lost_timeout_s", .type = ParameterType::Double, .default_value = 5.0, .min = 0.0,
                    .max = 60.0, .unit = "s", .help = "", .choices = {}}};
  const auto values = ownerValues(layered.value(), "tracker", tracker);
  QVERIFY(values);
  QCOMPARE(values->getDouble("gate_px", 0.0), 30.0);
  QCOMPARE(values->getDouble("min_certainty", 0.0), 0.3);
  QCOMPARE(values->getDouble("lost_timeout_s", 0.0), 5.0);

  // Saved, the defaults in force for the pipeline's owners come along; the simulator's do too
  // (it is the source), a reload is a user layer.
  const std::string saved = dir.filePath("saved.json").toStdString();
  QVERIFY(saveConfiguration(saved, layered.value()));
  const auto back = loadConfiguration(saved);
  QVERIFY(back);
  QCOMPARE(back->parameters.at("tracker").value("min_certainty").toDouble(), 0.3);
  QCOMPARE(back->parameters.at("simulator").value("loop").toBool(), true);
  QVERIFY(back->default_parameters.empty());
}

// resources/config/default.json loads and names a whole pipeline; the console's file lays its
// values over it.
void TestConfig::shippedDefaults() {
  const auto defaults = loadDefaultConfiguration();
  QVERIFY2(defaults, defaults.isOk() ? "" : defaults.error().c_str());
  QVERIFY(!defaults->source.empty() && !defaults->detectors.empty() && !defaults->solver.empty());
  QVERIFY(!defaults->default_uuv_path.empty() && !defaults->default_camera_path.empty());
  QVERIFY(!defaults->schedule.isEmpty());
  QVERIFY(defaults->schedule_from_defaults);
  QVERIFY(defaults->parameters.empty());  // everything shipped is a default, not a user's choice
  const auto console =
      loadDefaultConfiguration({std::string(DOCKSIGHT_RESOURCE_DIR) + "/config/console.json"});
  QVERIFY2(console, console.isOk() ? "" : console.error().c_str());
  QCOMPARE(console->default_parameters.at("tracker").value("exposure_controller").toString(), QStringLiteral("band"));
  QVERIFY(!console->default_parameters.at("tracker").value("exposure_blob_detector").toString().isEmpty());
  const auto missing = loadDefaultConfiguration({"/nonexistent/console.json"});
  QVERIFY(!missing);
}

QTEST_GUILESS_MAIN(TestConfig)
#include "tst_config.moc"
