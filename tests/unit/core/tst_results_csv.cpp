// The results CSV's filter columns: the filter's pose and verdict and the solver's pose, side
// by side and by name, after the per-LED columns; nan and 0 where a frame has neither.
#include <QTemporaryDir>
#include <QtTest>

#include "docksight/io/csv.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/units.hpp"

using namespace docksight;

namespace {

core::UuvModel twoLedUuv() {
  core::UuvModel uuv;
  uuv.leds.resize(2);
  uuv.leds[0].id = "nose";
  uuv.leds[1].id = "tail";
  return uuv;
}

core::Pose poseAt(double x_m, double yaw_deg) {
  core::Pose pose;
  pose.position_m = {x_m, 0.25, -0.5};
  pose.roll_rad = core::degToRad(5.0);
  pose.pitch_rad = core::degToRad(-2.0);
  pose.yaw_rad = core::degToRad(yaw_deg);
  return pose;
}

}  // namespace

class TestResultsCsv final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void filterColumnsFollowEverythingElse();
  void filterAndMeasurementArePairedByFrame();
};

void TestResultsCsv::filterColumnsFollowEverythingElse() {
  const auto columns = core::ResultsCsvWriter::columns(twoLedUuv());
  const auto at = [&columns](const std::string& name) {
    return static_cast<int>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  // Appended after the per-LED columns, never before: existing readers keep their indices.
  QVERIFY(at("filt_valid") > at("tail_v_px"));
  const char* appended[] = {"filt_valid", "filt_x_m", "filt_y_m", "filt_z_m", "filt_roll_deg", "filt_pitch_deg",
                            "filt_yaw_deg", "filt_rejected", "filt_nis", "meas_x_m", "meas_y_m", "meas_z_m",
                            "meas_roll_deg", "meas_pitch_deg", "meas_yaw_deg"};
  for (std::size_t i = 0; i < std::size(appended); ++i) QCOMPARE(at(appended[i]), at("filt_valid") + static_cast<int>(i));
  QCOMPARE(static_cast<int>(columns.size()), at("meas_yaw_deg") + 1);
  QCOMPARE(at("frame"), 0);
  QCOMPARE(at("exposure_us"), 13);
}

void TestResultsCsv::filterAndMeasurementArePairedByFrame() {
  QTemporaryDir directory;
  const std::string path = directory.filePath("results.csv").toStdString();
  auto writer = core::ResultsCsvWriter::create(path, twoLedUuv());
  QVERIFY(writer);

  core::FrameResult no_filter;  // frame 0: a pose, no filter running
  no_filter.measurement = core::PoseSolution{};
  no_filter.measurement->valid = true;
  no_filter.measurement->pose = poseAt(8.0, 179.0);
  QVERIFY(writer.value()->write(no_filter));

  core::FrameResult rejected;  // frame 1: the filter rejected a jumped pose and predicted
  rejected.sequence = 1;
  rejected.measurement = no_filter.measurement;
  rejected.measurement->pose = poseAt(9.0, -179.0);
  rejected.estimate = core::PoseEstimate{};
  rejected.estimate->valid = true;
  rejected.estimate->pose = poseAt(7.9, 179.5);
  rejected.estimate->measurement_rejected = true;
  rejected.estimate->innovation_nis = 412.5;
  QVERIFY(writer.value()->write(rejected));

  core::FrameResult coasted_out;  // frame 2: no pose, the filter past its coast
  coasted_out.sequence = 2;
  coasted_out.estimate = core::PoseEstimate{};
  QVERIFY(writer.value()->write(coasted_out));
  QVERIFY(writer.value()->finish());

  auto table = core::readCsv(path);
  QVERIFY2(table, table ? "" : table.error().c_str());
  QCOMPARE(table->rows.size(), std::size_t{3});
  const auto field = [&table](std::size_t row, const std::string& name) {
    return QString::fromStdString(table->rows[row][static_cast<std::size_t>(table->columnIndex(name))]);
  };
  QCOMPARE(field(0, "filt_valid"), QString("0"));
  QCOMPARE(field(0, "filt_x_m"), QString("nan"));
  QCOMPARE(field(0, "filt_nis"), QString("nan"));
  QCOMPARE(field(0, "meas_x_m").toDouble(), 8.0);
  QCOMPARE(field(0, "meas_yaw_deg").toDouble(), 179.0);
  // The pose columns hold the best pose: the filter's when it has one.
  QCOMPARE(field(1, "x_m").toDouble(), 7.9);
  QCOMPARE(field(1, "filt_valid"), QString("1"));
  QCOMPARE(field(1, "filt_x_m").toDouble(), 7.9);
  QCOMPARE(field(1, "filt_yaw_deg").toDouble(), 179.5);
  QCOMPARE(field(1, "filt_rejected"), QString("1"));
  QCOMPARE(field(1, "filt_nis").toDouble(), 412.5);
  QCOMPARE(field(1, "meas_x_m").toDouble(), 9.0);
  QCOMPARE(field(1, "meas_yaw_deg").toDouble(), -179.0);
  QCOMPARE(field(2, "filt_valid"), QString("0"));
  QCOMPARE(field(2, "filt_yaw_deg"), QString("nan"));
  QCOMPARE(field(2, "filt_rejected"), QString("0"));
  QCOMPARE(field(2, "meas_x_m"), QString("nan"));
}

QTEST_GUILESS_MAIN(TestResultsCsv)
#include "tst_results_csv.moc"
