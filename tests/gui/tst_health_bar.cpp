// HealthBar: the runner's counters on one line.
#include <QtTest>

#include <QLabel>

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
    QVERIFY(!text.contains(QStringLiteral("source:")));  // a source that keeps no health shows none
  }

  // A camera's own health: its counts while connected, DISCONNECTED in red once it is lost.
  void showsTheSourcesHealth() {
    ui::HealthBar bar;
    core::RunnerCounters counters;
    counters.source.reported = true;
    counters.source.frames = 120;
    counters.source.dropped = 2;
    counters.source.incomplete = 1;
    counters.source.reconnects = 1;
    bar.showCounters(counters, 25.0);
    QString text = bar.text();
    QVERIFY2(text.contains(QStringLiteral("source: connected, 120 frames, 2 dropped, 1 incomplete")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("1 reconnects")));
    counters.source.connected = false;
    bar.showCounters(counters, 25.0);
    text = bar.text();
    QVERIFY2(text.contains(QStringLiteral("source: DISCONNECTED")), qPrintable(text));
    QVERIFY(bar.findChild<QLabel*>(QStringLiteral("healthRates"))->styleSheet().contains(QStringLiteral("#d03030")));
  }
};

QTEST_MAIN(TestHealthBar)
#include "tst_health_bar.moc"
