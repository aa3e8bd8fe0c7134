// HealthBar: the runner's counters on one line.
#include <QtTest>

#include "docksight/ui/shell/health_bar.hpp"

using namespace docksight;

class TestHealthBar : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void showsCounters() {
    ui::HealthBar bar;
    core::RunnerCounters counters;
    counters.acquisition_fps = 25.0;
    counters.processing_fps = 24.5;
    counters.frames_dropped = 3;
    counters.last_latency_us = 12300.0;
    counters.stage_us = {{"detect.threshold", 2100.0}, {"track", 150.0}};
    bar.showCounters(counters, 25.0);
    const QString text = bar.text();
    QVERIFY2(text.contains(QStringLiteral("acquired 25.0 fps")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("processed 24.5 fps")));
    QVERIFY(text.contains(QStringLiteral("view 25.0 fps")));
    QVERIFY(text.contains(QStringLiteral("dropped 3")));
    QVERIFY(text.contains(QStringLiteral("latency 12.3 ms")));
    QVERIFY(text.contains(QStringLiteral("detect.threshold 2.10 ms")));
    QVERIFY(text.contains(QStringLiteral("track 0.15 ms")));
  }
};

QTEST_MAIN(TestHealthBar)
#include "tst_health_bar.moc"
