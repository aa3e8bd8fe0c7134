// docksight-cli codes as a user scripts it: the printed set and its JSON file agree with the
// core's designer, and bad options end with a message and exit code 2.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"
#include "docksight/identification/flash_codes.hpp"

namespace {

using docksight::fixtures::runCli;
using Run = docksight::fixtures::CliRun;

}  // namespace

class TestCliCodes final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void printsAndWritesTheDesignedSet() {
    QTemporaryDir work;
    QVERIFY(work.isValid());
    const QString json_path = work.filePath("codes.json");
    const Run run = runCli({"codes", "--leds", "5", "--bits", "12", "--json", json_path});
    QVERIFY2(run.exit_code == 0, run.err.constData());

    docksight::core::CodeSetOptions options;
    options.leds = 5;
    options.bits = 12;
    auto set = docksight::core::designCodeSet(options);
    QVERIFY2(set.isOk(), set.error().c_str());
    const QString out = QString::fromUtf8(run.out);
    for (std::size_t i = 0; i < set->codes.size(); ++i)
      QVERIFY2(out.contains(QString("%1 %2\n").arg(i).arg(QString::fromStdString(set->codes[i]))), run.out.constData());
    QVERIFY(out.contains(QString("min distance: %1\n").arg(set->min_distance)));
    QVERIFY(out.contains(QString("min self-distance: %1\n").arg(set->min_self_distance)));
    QVERIFY(out.contains(QString("correctable errors: %1\n").arg(set->correctable_errors)));
    QVERIFY(out.contains("frames to lock: 12\n"));
    QVERIFY(out.contains(QString("frames to lock with one missed frame: %1\n").arg(*set->frames_to_lock_with_erasure)));

    QFile file(json_path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    QCOMPARE(json.value("format").toString(), QString("docksight-flash-codes"));
    QCOMPARE(json.value("leds").toInt(), 5);
    QCOMPARE(json.value("bits").toInt(), 12);
    QCOMPARE(json.value("min_on_fraction").toDouble(), 0.5);
    QCOMPARE(json.value("max_off_run").toInt(), 2);
    const QJsonArray codes = json.value("codes").toArray();
    QCOMPARE(codes.size(), 5);
    for (qsizetype i = 0; i < codes.size(); ++i)
      QCOMPARE(codes[i].toString().toStdString(), set->codes[static_cast<std::size_t>(i)]);
    QCOMPARE(json.value("min_distance").toInt(), static_cast<int>(set->min_distance));
    QCOMPARE(json.value("min_self_distance").toInt(), static_cast<int>(set->min_self_distance));
    QCOMPARE(json.value("correctable_errors").toInt(), static_cast<int>(set->correctable_errors));
    QCOMPARE(json.value("frames_to_lock").toInt(), 12);
    QCOMPARE(json.value("frames_to_lock_with_erasure").toInt(), static_cast<int>(*set->frames_to_lock_with_erasure));
    QCOMPARE(json.value("proven_optimal").toBool(), set->proven_optimal);
  }

  void refusesBadOptions_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    QTest::newRow("no bits") << QStringList{"--leds", "5"} << "are required";
    QTest::newRow("one LED") << QStringList{"--leds", "1", "--bits", "8"} << "--leds takes a whole number";
    QTest::newRow("bits not a number") << QStringList{"--leds", "5", "--bits", "eight"} << "--bits takes a whole number";
    QTest::newRow("too many bits") << QStringList{"--leds", "5", "--bits", "30"} << "from 2 to 24";
    QTest::newRow("fraction") << QStringList{"--leds", "5", "--bits", "8", "--min-on-fraction", "2"}
                              << "--min-on-fraction takes a number from 0 to 1";
    QTest::newRow("negative off run") << QStringList{"--leds", "5", "--bits", "8", "--max-off-run", "-1"}
                                      << "--max-off-run takes a whole number";
    QTest::newRow("impossible") << QStringList{"--leds", "40", "--bits", "8"} << "too few for 40 LEDs";
    QTest::newRow("stray argument") << QStringList{"--leds", "5", "--bits", "8", "extra"} << "unexpected argument";
  }
  void refusesBadOptions() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const Run run = runCli(QStringList{"codes"} + arguments);
    QVERIFY(run.exited);
    QCOMPARE(run.exit_code, 2);
    QVERIFY2(run.err.contains(message.toUtf8()), run.err.constData());
    QVERIFY(run.out.isEmpty());
  }
};

QTEST_GUILESS_MAIN(TestCliCodes)
#include "tst_cli_codes.moc"
