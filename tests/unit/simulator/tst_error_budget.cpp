// Error budget files (error_budget.hpp): the shipped budgets load, and a budget with a missing
// field, an unknown key, a negative or non-finite deviation is refused naming the field.
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

#include "docksight/io/json_file.hpp"
#include "docksight/simulator/error_budget.hpp"

using namespace docksight::core;

namespace {

// A complete, valid budget whose deviations are all 0.1, as JSON text to be edited.
QJsonObject completeBudget() {
  return QJsonObject{
      {"camera", QJsonObject{{"focal_fraction", 0.1}, {"principal_point_px", 0.1}, {"k1", 0.1}, {"k2", 0.1},
                             {"port_distance_m", 0.1}, {"port_tilt_deg", 0.1}}},
      {"leds", QJsonObject{{"position_mm", 0.1}, {"apparent_centre_mm_per_rad", 0.1}}},
      {"camera_vibration_deg", 0.1},
      {"reference_truth", QJsonObject{{"range_fraction", 0.1}, {"bearing_deg", 0.1}, {"elevation_deg", 0.1},
                                      {"roll_deg", 0.1}, {"pitch_deg", 0.1}, {"yaw_deg", 0.1}}}};
}

// Sets (or with an undefined value removes) `group`.`key`; an empty group is the top level.
QJsonObject edited(const QString& group, const QString& key, const QJsonValue& value) {
  QJsonObject budget = completeBudget();
  QJsonObject target = group.isEmpty() ? budget : budget.value(group).toObject();
  if (value.isUndefined()) target.remove(key);
  else target.insert(key, value);
  if (group.isEmpty()) return target;
  budget.insert(group, target);
  return budget;
}

}  // namespace

class TestErrorBudget final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void completeBudgetLoads() {
    auto budget = errorBudgetFromJson(completeBudget(), "test.json");
    QVERIFY2(budget.isOk(), budget.error().c_str());
    QCOMPARE(budget->camera.port_tilt_deg, 0.1);
    QCOMPARE(budget->reference_truth.yaw_deg, 0.1);
    QVERIFY(!budget->isZero());
    // Written and read back unchanged.
    auto again = errorBudgetFromJson(errorBudgetToJson(budget.value()), "again.json");
    QVERIFY2(again.isOk(), again.error().c_str());
    QCOMPARE(errorBudgetToJson(again.value()), errorBudgetToJson(budget.value()));
  }

  void badBudgetsAreRefusedNamingTheField_data() {
    QTest::addColumn<QString>("group");
    QTest::addColumn<QString>("key");
    QTest::addColumn<QJsonValue>("value");
    QTest::addColumn<QString>("expected");
    const QJsonValue missing(QJsonValue::Undefined);
    QTest::newRow("negative focal") << "camera" << "focal_fraction" << QJsonValue(-0.1)
                                    << "test.json: camera.focal_fraction: must be >= 0, got -0.1";
    QTest::newRow("missing k2") << "camera" << "k2" << missing << "test.json: camera.k2: is missing";
    QTest::newRow("unknown camera key") << "camera" << "k3" << QJsonValue(0.0) << "test.json: camera.k3: unknown key";
    QTest::newRow("negative LED survey") << "leds" << "position_mm" << QJsonValue(-2.0)
                                         << "test.json: leds.position_mm: must be >= 0, got -2";
    QTest::newRow("missing apparent centre") << "leds" << "apparent_centre_mm_per_rad" << missing
                                             << "test.json: leds.apparent_centre_mm_per_rad: is missing";
    QTest::newRow("vibration as text") << "" << "camera_vibration_deg" << QJsonValue("0.1")
                                       << "test.json: camera_vibration_deg: must be a number";
    QTest::newRow("missing vibration") << "" << "camera_vibration_deg" << missing
                                       << "test.json: camera_vibration_deg: is missing";
    QTest::newRow("unknown top-level key") << "" << "camera_vibration" << QJsonValue(0.1)
                                           << "test.json: camera_vibration: unknown key";
    QTest::newRow("missing group") << "" << "reference_truth" << missing << "test.json: reference_truth: is missing";
    QTest::newRow("group not an object") << "" << "leds" << QJsonValue(3.0) << "test.json: leds: must be an object";
    QTest::newRow("negative yaw") << "reference_truth" << "yaw_deg" << QJsonValue(-1e-9)
                                  << "test.json: reference_truth.yaw_deg: must be >= 0";
    QTest::newRow("unknown reference key") << "reference_truth" << "depth_m" << QJsonValue(0.0)
                                           << "test.json: reference_truth.depth_m: unknown key";
    QTest::newRow("infinite k1") << "camera" << "k1" << QJsonValue(std::numeric_limits<double>::infinity())
                                 << "test.json: camera.k1: must be finite";
    QTest::newRow("NaN pitch") << "reference_truth" << "pitch_deg" << QJsonValue(std::nan(""))
                               << "test.json: reference_truth.pitch_deg: must be finite";
    QTest::newRow("description not text") << "" << "description" << QJsonValue(1.0)
                                          << "test.json: description: must be a string";
  }

  void badBudgetsAreRefusedNamingTheField() {
    QFETCH(QString, group);
    QFETCH(QString, key);
    QFETCH(QJsonValue, value);
    QFETCH(QString, expected);
    auto budget = errorBudgetFromJson(edited(group, key, value), "test.json");
    QVERIFY(!budget.isOk());
    QVERIFY2(QString::fromStdString(budget.error()).startsWith(expected), budget.error().c_str());
  }

  void shippedBudgetsLoadByName_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("zero");
    QTest::newRow("none") << "none" << true;
    QTest::newRow("report-2018") << "report-2018" << false;
    QTest::newRow("careful") << "careful" << false;
  }

  void shippedBudgetsLoadByName() {
    QFETCH(QString, name);
    QFETCH(bool, zero);
    auto budget = loadErrorBudget(name.toStdString());
    QVERIFY2(budget.isOk(), budget.error().c_str());
    QCOMPARE(budget->isZero(), zero);
    QVERIFY(!budget->description.empty());
  }

  void carefulIsTighterThanTheReport() {
    auto report = loadErrorBudget("report-2018");
    auto careful = loadErrorBudget("careful");
    QVERIFY(report.isOk() && careful.isOk());
    QVERIFY(careful->camera.focal_fraction < report->camera.focal_fraction);
    QVERIFY(careful->camera.principal_point_px < report->camera.principal_point_px);
    QVERIFY(careful->leds.position_mm < report->leds.position_mm);
    QVERIFY(careful->reference_truth.bearing_deg < report->reference_truth.bearing_deg);
  }

  void pathsAndUnknownNames() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("mine.json").toStdString();
    QVERIFY(writeJsonAtomically(path, completeBudget()).isOk());
    auto budget = loadErrorBudget(path);
    QVERIFY2(budget.isOk(), budget.error().c_str());
    QCOMPARE(budget->leds.position_mm, 0.1);
    auto unknown = loadErrorBudget("sloppy");
    QVERIFY(!unknown.isOk());
    QVERIFY2(unknown.error().find("report-2018") != std::string::npos, unknown.error().c_str());
    auto missing_file = loadErrorBudget(dir.filePath("absent.json").toStdString());
    QVERIFY(!missing_file.isOk());
    QVERIFY2(missing_file.error().find("absent.json") != std::string::npos, missing_file.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TestErrorBudget)
#include "tst_error_budget.moc"
