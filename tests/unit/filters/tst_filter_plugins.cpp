// The filter plugins as the pipeline meets them: through the plugin registry, from the build
// tree's plugin directory, with their schemas from the metadata.
#include <QtTest>

#include "docksight/plugin_registry.hpp"
#include "filter_test_support.hpp"

using namespace docksight;

namespace {

std::string pluginDirectory() { return std::string(DOCKSIGHT_BINARY_DIR) + "/lib/docksight/plugins"; }

const core::ParameterSpec* findParameter(const core::ParameterSchema& schema, const std::string& name) {
  for (const auto& spec : schema)
    if (spec.name == name) return &spec;
  return nullptr;
}

}  // namespace

class TestFilterPlugins final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void schemasDeclareTheParameters_data();
  void schemasDeclareTheParameters();
  void instancesFilterAndRefuseBadValues_data();
  void instancesFilterAndRefuseBadValues();

 private:
  std::unique_ptr<core::PluginRegistry> registry_;
};

void TestFilterPlugins::initTestCase() {
  registry_ = std::make_unique<core::PluginRegistry>(core::PluginContext{});
  registry_->loadDirectory(pluginDirectory());
  for (const auto& rejected : registry_->rejected()) qWarning("rejected %s: %s", rejected.path.c_str(), rejected.reason.c_str());
  for (const char* id : {"kalman", "ewma"}) QVERIFY2(registry_->find(core::PluginKind::Filter, id) != nullptr, id);
}

void TestFilterPlugins::schemasDeclareTheParameters_data() {
  QTest::addColumn<QString>("id");
  QTest::addColumn<QString>("parameter");
  QTest::addColumn<QString>("unit");
  for (const auto& [name, unit] : std::vector<std::pair<const char*, const char*>>{
           {"acceleration_noise_mps2", "m/s^2"}, {"angular_acceleration_noise_dps2", "deg/s^2"},
           {"position_sigma_m", "m"}, {"angle_sigma_deg", "deg"}, {"gate_probability", ""},
           {"max_consecutive_rejections", "frames"}, {"max_coast_s", "s"}})
    QTest::newRow(qPrintable(QString("kalman ") + name)) << "kalman" << name << unit;
  QTest::newRow("ewma alpha") << "ewma" << "alpha" << "";
  QTest::newRow("ewma max_hold_s") << "ewma" << "max_hold_s" << "s";
}

void TestFilterPlugins::schemasDeclareTheParameters() {
  QFETCH(QString, id);
  QFETCH(QString, parameter);
  QFETCH(QString, unit);
  const core::PluginInfo* info = registry_->find(core::PluginKind::Filter, id.toStdString());
  QVERIFY(info);
  const core::ParameterSpec* spec = findParameter(info->schema, parameter.toStdString());
  QVERIFY(spec);
  QCOMPARE(QString::fromStdString(spec->unit), unit);
  QVERIFY(!spec->help.empty());
}

void TestFilterPlugins::instancesFilterAndRefuseBadValues_data() {
  QTest::addColumn<QString>("id");
  QTest::addColumn<QString>("bad_parameter");
  QTest::addColumn<double>("bad_value");
  QTest::newRow("kalman") << "kalman" << "gate_probability" << 0.1;
  QTest::newRow("ewma") << "ewma" << "alpha" << 0.0;
}

void TestFilterPlugins::instancesFilterAndRefuseBadValues() {
  QFETCH(QString, id);
  QFETCH(QString, bad_parameter);
  QFETCH(double, bad_value);
  auto created = registry_->createFilter(id.toStdString());
  QVERIFY2(created, created ? "" : created.error().c_str());
  auto filter = std::move(created).value();
  core::ParameterSet bad;
  bad.set(bad_parameter.toStdString(), bad_value);
  QVERIFY(!filter->setParameters(bad));
  const core::Pose truth = test::ConstantVelocityTrajectory{}.at(0.0);
  const core::PoseEstimate first = filter->update(0, test::exactMeasurement(truth));
  QVERIFY(first.valid);
  QVERIFY(test::positionError_m(first.pose, truth) < 1e-12);
  filter->reset();
  QVERIFY(!filter->update(test::kFramePeriod_ns, std::nullopt).valid);
}

QTEST_GUILESS_MAIN(TestFilterPlugins)
#include "tst_filter_plugins.moc"
