// AlarmConditions: a condition shows until it clears or is acknowledged, and shows again when
// it comes back; the recorder overflow ends when acknowledged.
#include <QtTest>

#include "docksight/ui/session/alarm_conditions.hpp"

using namespace docksight;

Q_DECLARE_METATYPE(docksight::ui::AlarmKind)

class TestAlarmConditions : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void showsUntilClearedOrAcknowledged_data() {
    QTest::addColumn<ui::AlarmKind>("kind");
    QTest::newRow("lost") << ui::AlarmKind::Lost;
    QTest::newRow("disconnected") << ui::AlarmKind::SourceDisconnected;
    QTest::newRow("ambiguous") << ui::AlarmKind::IdentificationAmbiguous;
  }
  void showsUntilClearedOrAcknowledged() {
    QFETCH(ui::AlarmKind, kind);
    ui::AlarmConditions alarms;
    QVERIFY(alarms.shown().empty());
    QVERIFY(alarms.set(kind, true, "why"));
    QCOMPARE(alarms.shown().size(), std::size_t{1});
    QCOMPARE(alarms.shown()[0].reason, std::string("why"));
    QVERIFY(!alarms.set(kind, true));  // still active, nothing new
    QCOMPARE(alarms.shown()[0].reason, std::string("why"));
    QVERIFY(alarms.set(kind, false));  // the condition cleared
    QVERIFY(alarms.shown().empty());
    // Acknowledged: hidden while it lasts, shown again when it comes back.
    QVERIFY(alarms.set(kind, true, "again"));
    QVERIFY(alarms.acknowledge());
    QVERIFY(alarms.shown().empty());
    QVERIFY(alarms.isActive(kind));
    QVERIFY(!alarms.set(kind, true, "still"));
    QVERIFY(alarms.shown().empty());
    QVERIFY(!alarms.set(kind, false));  // it was not shown
    QVERIFY(alarms.set(kind, true, "back"));
    QCOMPARE(alarms.shown()[0].reason, std::string("back"));
  }

  void recorderOverflowEndsWhenAcknowledged() {
    ui::AlarmConditions alarms;
    alarms.raise(ui::AlarmKind::RecorderOverflow, "3 frames not written");
    alarms.set(ui::AlarmKind::Lost, true, "no LED");
    QCOMPARE(alarms.shown().size(), std::size_t{2});
    QCOMPARE(ui::toString(alarms.shown()[0].kind), ui::toString(ui::AlarmKind::Lost));  // in AlarmKind order
    QVERIFY(alarms.acknowledge());
    QVERIFY(!alarms.isActive(ui::AlarmKind::RecorderOverflow));
    QVERIFY(alarms.isActive(ui::AlarmKind::Lost));
    QVERIFY(!alarms.acknowledge());  // nothing left to show
    alarms.raise(ui::AlarmKind::RecorderOverflow, "5 frames not written");
    QCOMPARE(alarms.shown().size(), std::size_t{1});
    QCOMPARE(alarms.shown()[0].reason, std::string("5 frames not written"));
  }
};

QTEST_GUILESS_MAIN(TestAlarmConditions)
#include "tst_alarm_conditions.moc"
