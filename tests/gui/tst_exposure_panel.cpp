// ExposurePanel: applied values, the controller's band, and the operator's manual controls.
#include <QtTest>

#include <QRadioButton>
#include <QSlider>

#include "docksight/ui/panels/exposure_panel.hpp"

using namespace docksight;

class TestExposurePanel : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void showsAppliedValues_data() {
    QTest::addColumn<double>("exposure_us");
    QTest::addColumn<QString>("text");
    QTest::newRow("microseconds") << 12.5 << QStringLiteral("12.5 us");
    QTest::newRow("milliseconds") << 2500.0 << QStringLiteral("2.50 ms");
    QTest::newRow("long") << 250000.0 << QStringLiteral("250 ms");
  }
  void showsAppliedValues() {
    QFETCH(double, exposure_us);
    QFETCH(QString, text);
    ui::ExposurePanel panel;
    core::FrameResult result;
    result.exposure_us = exposure_us;
    result.gain_db = 6.0;
    result.exposure_command_us = exposure_us * 1.2;
    panel.showResult(result);
    QCOMPARE(panel.valueText(QStringLiteral("applied")), text);
    QCOMPARE(panel.valueText(QStringLiteral("gain")), QStringLiteral("6.0 dB"));
    QVERIFY(panel.valueText(QStringLiteral("command")) != QStringLiteral("hold"));
    // In auto the manual field follows the camera.
    QCOMPARE(panel.manualExposureUs(), exposure_us);
  }

  void blobAgainstTargetBand_data() {
    QTest::addColumn<double>("area");
    QTest::addColumn<QString>("where");
    QTest::newRow("small") << 20.0 << QStringLiteral("exposure up");
    QTest::newRow("inside") << 55.0 << QStringLiteral("in band");
    QTest::newRow("large") << 90.0 << QStringLiteral("exposure down");
  }
  void blobAgainstTargetBand() {
    QFETCH(double, area);
    QFETCH(QString, where);
    ui::ExposurePanel panel;
    panel.setTargetBand(40.0, 70.0);
    QCOMPARE(panel.valueText(QStringLiteral("band")), QStringLiteral("40 – 70 px"));
    core::FrameResult result;
    result.blob_area_px = area;
    panel.showResult(result);
    QVERIFY2(panel.valueText(QStringLiteral("blob")).contains(where), qPrintable(panel.valueText("blob")));
  }

  // The band shown is the one the frame's controller used, so a live change of it shows.
  void bandFollowsTheResult() {
    ui::ExposurePanel panel;
    core::FrameResult result;
    result.exposure_band_low_px = 100.0;
    result.exposure_band_high_px = 250.0;
    result.blob_area_px = 90.0;
    panel.showResult(result);
    QCOMPARE(panel.valueText(QStringLiteral("band")), QStringLiteral("100 – 250 px"));
    QVERIFY(panel.valueText(QStringLiteral("blob")).contains(QStringLiteral("exposure up")));
  }

  void switchingToManualStartsAtTheAppliedExposure() {
    ui::ExposurePanel panel;
    QSignalSpy mode(&panel, &ui::ExposurePanel::manualModeRequested);
    QSignalSpy exposure(&panel, &ui::ExposurePanel::manualExposureRequested);
    QSignalSpy gain(&panel, &ui::ExposurePanel::manualGainRequested);
    core::FrameResult result;
    result.exposure_us = 3300.0;
    result.gain_db = 2.0;
    panel.showResult(result);
    panel.findChild<QRadioButton*>(QStringLiteral("exposureManual"))->click();
    QVERIFY(panel.isManual());
    QCOMPARE(mode.count(), 1);
    QCOMPARE(mode.at(0).at(0).toBool(), true);
    QCOMPARE(exposure.count(), 1);
    QCOMPARE(exposure.at(0).at(0).toDouble(), 3300.0);
    QCOMPARE(gain.count(), 1);
    QCOMPARE(gain.at(0).at(0).toDouble(), 2.0);

    // The logarithmic slider: full travel is the source's range.
    auto* slider = panel.findChild<QSlider*>(QStringLiteral("exposureSlider"));
    slider->setValue(slider->maximum());
    QCOMPARE(exposure.last().at(0).toDouble(), 1.0e6);
    panel.requestExposure(1234.0);
    QCOMPARE(exposure.last().at(0).toDouble(), 1234.0);

    // Back to auto: no more manual values.
    const int before = exposure.count();
    panel.findChild<QRadioButton*>(QStringLiteral("exposureAuto"))->click();
    QCOMPARE(mode.last().at(0).toBool(), false);
    QCOMPARE(exposure.count(), before);
  }

  void sourceWithoutExposureControl() {
    ui::ExposurePanel panel;
    core::SourceCapabilities recording;
    recording.live = false;
    panel.setCapabilities(recording);
    QVERIFY(!panel.findChild<QRadioButton*>(QStringLiteral("exposureManual"))->isEnabled());
  }
};

QTEST_MAIN(TestExposurePanel)
#include "tst_exposure_panel.moc"
