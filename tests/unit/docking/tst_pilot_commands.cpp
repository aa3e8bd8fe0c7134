// PilotRateStepper: each command changes one rate by its step, clamped to the limits; Stop
// zeroes every rate; the changed rates come out as the simulator's parameter names.
#include <QtTest>

#include "docksight/docking/pilot_commands.hpp"

using namespace docksight::core;

Q_DECLARE_METATYPE(docksight::core::PilotCommand)

class TestPilotCommands final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void eachCommandStepsOneRate_data() {
    QTest::addColumn<PilotCommand>("command");
    QTest::addColumn<int>("presses");
    QTest::addColumn<QString>("parameter");
    QTest::addColumn<double>("value");
    QTest::newRow("surge forward") << PilotCommand::SurgeForward << 3 << kSurgeParameter << 0.3;
    QTest::newRow("surge astern") << PilotCommand::SurgeAstern << 2 << kSurgeParameter << -0.2;
    QTest::newRow("sway starboard") << PilotCommand::SwayStarboard << 1 << kSwayParameter << 0.1;
    QTest::newRow("sway port") << PilotCommand::SwayPort << 4 << kSwayParameter << -0.4;
    QTest::newRow("heave down") << PilotCommand::HeaveDown << 1 << kHeaveParameter << 0.1;
    QTest::newRow("heave up") << PilotCommand::HeaveUp << 1 << kHeaveParameter << -0.1;
    QTest::newRow("yaw starboard") << PilotCommand::YawStarboard << 5 << kYawRateParameter << 10.0;
    QTest::newRow("yaw port") << PilotCommand::YawPort << 1 << kYawRateParameter << -2.0;
    QTest::newRow("clamped at the limit") << PilotCommand::SurgeForward << 40 << kSurgeParameter << 3.0;
  }
  void eachCommandStepsOneRate() {
    QFETCH(PilotCommand, command);
    QFETCH(int, presses);
    QFETCH(QString, parameter);
    QFETCH(double, value);
    PilotRateStepper stepper;
    for (int i = 0; i < presses; ++i) stepper.apply(command);
    const auto changed = stepper.changedParameters(PilotRates{});
    QCOMPARE(changed.size(), std::size_t{1});
    QCOMPARE(QString::fromStdString(changed.front().first), parameter);
    QCOMPARE(changed.front().second, value);  // kept on a 1e-6 grid: exact
  }

  void stopZeroesEveryRate() {
    PilotRateStepper stepper;
    stepper.setLinearStep(0.25);
    stepper.setYawStep(5.0);
    stepper.apply(PilotCommand::SurgeForward);
    stepper.apply(PilotCommand::YawPort);
    QCOMPARE(stepper.rates().surge_mps, 0.25);
    QCOMPARE(stepper.rates().yaw_rate_dps, -5.0);
    const PilotRates before = stepper.rates();
    QVERIFY(stepper.apply(PilotCommand::Stop));
    QVERIFY(stepper.rates() == PilotRates{});
    QCOMPARE(stepper.changedParameters(before).size(), std::size_t{2});
    QVERIFY(!stepper.apply(PilotCommand::Stop));  // nothing left to change
  }

  void limitsAndStepsAreChecked() {
    PilotRateStepper stepper;
    stepper.setLinearStep(-1.0);  // ignored
    QCOMPARE(stepper.linearStep(), 0.1);
    stepper.setRates({.surge_mps = 2.0, .yaw_rate_dps = 30.0});
    stepper.setLimits(1.0, 20.0);
    QCOMPARE(stepper.rates().surge_mps, 1.0);
    QCOMPARE(stepper.rates().yaw_rate_dps, 20.0);
    QVERIFY(!stepper.apply(PilotCommand::SurgeForward));
  }
};

QTEST_GUILESS_MAIN(TestPilotCommands)
#include "tst_pilot_commands.moc"
