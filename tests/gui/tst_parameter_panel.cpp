// ParameterPanel: editors built from schemas, edits sent as typed values, values refreshed.
#include <QtTest>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

#include "docksight/plugin_registry.hpp"
#include "docksight/ui/panels/parameter_panel.hpp"
#include "docksight/ui/panels/parameter_variant.hpp"

using namespace docksight;

namespace {

core::ParameterSchema schema() {
  core::ParameterSchema s;
  s.push_back({.name = "percentile", .type = core::ParameterType::Double, .default_value = 99.9, .min = 90.0,
               .max = 99.9999, .unit = "%", .help = "threshold percentile", .choices = {}});
  s.push_back({.name = "erode_px", .type = core::ParameterType::Int, .default_value = std::int64_t{3}, .min = 1.0,
               .max = 15.0, .unit = "px", .help = "erosion", .choices = {}});
  s.push_back({.name = "enabled", .type = core::ParameterType::Bool, .default_value = true, .min = {}, .max = {},
               .unit = "", .help = "on", .choices = {}});
  s.push_back({.name = "channel", .type = core::ParameterType::Choice, .default_value = std::string("luminance"),
               .min = {}, .max = {}, .unit = "", .help = "channel", .choices = {"luminance", "blue", "green"}});
  s.push_back({.name = "label", .type = core::ParameterType::String, .default_value = std::string("a"), .min = {},
               .max = {}, .unit = "", .help = "text", .choices = {}});
  return s;
}

}  // namespace

class TestParameterPanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void editorsFollowTheSchema() {
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}, {"tracker", {}}});
    QCOMPARE(panel.owners(), (std::vector<std::string>{"threshold", "tracker"}));
    auto* percentile = qobject_cast<QDoubleSpinBox*>(panel.editor("threshold", "percentile"));
    QVERIFY(percentile != nullptr);
    QCOMPARE(percentile->minimum(), 90.0);
    QCOMPARE(percentile->value(), 99.9);
    QVERIFY(percentile->suffix().contains(QStringLiteral("%")));
    auto* erode = qobject_cast<QSpinBox*>(panel.editor("threshold", "erode_px"));
    QVERIFY(erode != nullptr);
    QCOMPARE(erode->maximum(), 15);
    QCOMPARE(erode->value(), 3);
    QVERIFY(qobject_cast<QCheckBox*>(panel.editor("threshold", "enabled"))->isChecked());
    auto* channel = qobject_cast<QComboBox*>(panel.editor("threshold", "channel"));
    QCOMPARE(channel->count(), 3);
    QCOMPARE(channel->currentText(), QStringLiteral("luminance"));
    QCOMPARE(qobject_cast<QLineEdit*>(panel.editor("threshold", "label"))->text(), QStringLiteral("a"));
    QVERIFY(panel.editor("threshold", "nothing") == nullptr);
  }

  // A parameter declared only in a plugin's metadata (the fixture's report_gain, which its code
  // never names) gets its editor from the registry's schema like any other.
  void metadataOnlyParameterGetsAnEditor() {
    core::PluginRegistry registry(core::PluginContext{});
    registry.loadDirectory(DOCKSIGHT_FIXTURE_PLUGIN_DIR);
    const core::PluginInfo* info = registry.find(core::PluginKind::Detector, "fixture-brightest");
    QVERIFY(info != nullptr);
    ui::ParameterPanel panel;
    panel.setSchemas({{info->id, info->schema}});
    auto* gain = qobject_cast<QDoubleSpinBox*>(panel.editor(info->id, "report_gain"));
    QVERIFY(gain != nullptr);
    QCOMPARE(gain->minimum(), 0.5);
    QCOMPARE(gain->maximum(), 4.0);
    QCOMPARE(gain->value(), 1.0);
  }

  void editsAreSentTyped_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("type");
    QTest::newRow("double") << QStringLiteral("percentile") << static_cast<int>(QMetaType::Double);
    QTest::newRow("int") << QStringLiteral("erode_px") << static_cast<int>(QMetaType::LongLong);
    QTest::newRow("bool") << QStringLiteral("enabled") << static_cast<int>(QMetaType::Bool);
    QTest::newRow("choice") << QStringLiteral("channel") << static_cast<int>(QMetaType::QString);
  }
  void editsAreSentTyped() {
    QFETCH(QString, name);
    QFETCH(int, type);
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}});
    QSignalSpy edited(&panel, &ui::ParameterPanel::parameterEdited);
    QWidget* editor = panel.editor("threshold", name.toStdString());
    if (auto* d = qobject_cast<QDoubleSpinBox*>(editor)) d->setValue(99.5);
    if (auto* i = qobject_cast<QSpinBox*>(editor)) i->setValue(5);
    if (auto* b = qobject_cast<QCheckBox*>(editor)) b->setChecked(false);
    if (auto* c = qobject_cast<QComboBox*>(editor)) c->setCurrentIndex(2);
    QCOMPARE(edited.count(), 1);
    QCOMPARE(edited.at(0).at(0).toString(), QStringLiteral("threshold"));
    QCOMPARE(edited.at(0).at(1).toString(), name);
    const QVariant value = edited.at(0).at(2).value<QVariant>();
    QCOMPARE(value.typeId(), type);
    // And back to the pipeline's value type.
    const core::ParameterValue converted = ui::fromVariant(value);
    if (type == QMetaType::Double) QCOMPARE(std::get<double>(converted), 99.5);
    if (type == QMetaType::LongLong) QCOMPARE(std::get<std::int64_t>(converted), std::int64_t{5});
    if (type == QMetaType::Bool) QCOMPARE(std::get<bool>(converted), false);
    if (type == QMetaType::QString) QCOMPARE(std::get<std::string>(converted), std::string("green"));
  }

  void valuesFromThePipelineDoNotEcho() {
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}});
    QSignalSpy edited(&panel, &ui::ParameterPanel::parameterEdited);
    core::ParameterSet values;
    values.set("percentile", 99.0);
    values.set("erode_px", std::int64_t{7});
    values.set("channel", std::string("blue"));
    values.set("unknown", 1.0);
    panel.setValues("threshold", values);
    QCOMPARE(edited.count(), 0);
    QCOMPARE(qobject_cast<QDoubleSpinBox*>(panel.editor("threshold", "percentile"))->value(), 99.0);
    QCOMPARE(qobject_cast<QSpinBox*>(panel.editor("threshold", "erode_px"))->value(), 7);
    QCOMPARE(qobject_cast<QComboBox*>(panel.editor("threshold", "channel"))->currentText(), QStringLiteral("blue"));
  }

  // A value that differs from the default is marked (dot, bold name, the default in the
  // tooltip), whether the pipeline reports it or the operator types it; back at the default, the
  // mark goes.
  void changedValuesAreMarked_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QVariant>("changed");
    QTest::newRow("double") << QStringLiteral("percentile") << QVariant(99.0);
    QTest::newRow("int") << QStringLiteral("erode_px") << QVariant(qlonglong{7});
    QTest::newRow("bool") << QStringLiteral("enabled") << QVariant(false);
    QTest::newRow("choice") << QStringLiteral("channel") << QVariant(QStringLiteral("blue"));
    QTest::newRow("string") << QStringLiteral("label") << QVariant(QStringLiteral("b"));
  }
  void changedValuesAreMarked() {
    QFETCH(QString, name);
    QFETCH(QVariant, changed);
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}, {"gradient", schema()}});
    const std::string parameter = name.toStdString();
    QVERIFY(!panel.isChanged("threshold", parameter));
    QVERIFY(!panel.resetButton("threshold")->isEnabled());
    core::ParameterSet values;
    values.set(parameter, ui::fromVariant(changed));
    panel.setValues("threshold", values);
    QVERIFY(panel.isChanged("threshold", parameter));
    QVERIFY(!panel.isChanged("gradient", parameter));
    QVERIFY(panel.resetButton("threshold")->isEnabled());
    QVERIFY(!panel.resetButton("gradient")->isEnabled());
    // The editor's label carries the mark.
    auto* label = panel.findChild<QLabel*>(QStringLiteral("threshold/%1/label").arg(name));
    QVERIFY(label != nullptr);
    QVERIFY(label->text().startsWith(QChar(0x25CF)));
    QVERIFY(label->font().bold());
    QVERIFY(label->toolTip().contains(QStringLiteral("changed from the default")));
    // Back at the default: unmarked.
    const core::ParameterSchema specs = schema();
    const auto& spec = *std::find_if(specs.begin(), specs.end(), [&](const auto& s) { return s.name == parameter; });
    core::ParameterSet defaults;
    defaults.set(parameter, spec.default_value);
    panel.setValues("threshold", defaults);
    QVERIFY(!panel.isChanged("threshold", parameter));
    QVERIFY(!label->font().bold());
    QCOMPARE(label->text(), name);
  }

  void anEditIsMarkedAtOnce() {
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}});
    qobject_cast<QSpinBox*>(panel.editor("threshold", "erode_px"))->setValue(9);
    QVERIFY(panel.isChanged("threshold", "erode_px"));
    QVERIFY(!panel.isChanged("threshold", "percentile"));
  }

  // Reset sends the default of each changed parameter of that owner only, and shows it.
  void resetSendsTheOwnersChangedDefaults() {
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}, {"gradient", schema()}});
    core::ParameterSet values;
    values.set("percentile", 99.0);
    values.set("erode_px", std::int64_t{3});  // the default
    values.set("channel", std::string("green"));
    panel.setValues("threshold", values);
    panel.setValues("gradient", values);
    QSignalSpy edited(&panel, &ui::ParameterPanel::parameterEdited);
    panel.resetButton("threshold")->click();
    QCOMPARE(edited.count(), 2);
    std::map<QString, QVariant> sent;
    for (const auto& arguments : edited) {
      QCOMPARE(arguments.at(0).toString(), QStringLiteral("threshold"));
      sent[arguments.at(1).toString()] = arguments.at(2).value<QVariant>();
    }
    QCOMPARE(sent.size(), std::size_t{2});
    QCOMPARE(sent.at(QStringLiteral("percentile")).toDouble(), 99.9);
    QCOMPARE(sent.at(QStringLiteral("channel")).toString(), QStringLiteral("luminance"));
    QVERIFY(!panel.isChanged("threshold", "percentile"));
    QVERIFY(!panel.resetButton("threshold")->isEnabled());
    QCOMPARE(qobject_cast<QDoubleSpinBox*>(panel.editor("threshold", "percentile"))->value(), 99.9);
    QVERIFY(panel.isChanged("gradient", "percentile"));  // the other owner keeps its values
  }

  void rebuildingReplacesEditors() {
    ui::ParameterPanel panel;
    panel.setSchemas({{"threshold", schema()}});
    panel.setSchemas({{"gradient", schema()}});
    QVERIFY(panel.editor("threshold", "percentile") == nullptr);
    QVERIFY(panel.editor("gradient", "percentile") != nullptr);
  }
};

QTEST_MAIN(TestParameterPanel)
#include "tst_parameter_panel.moc"
