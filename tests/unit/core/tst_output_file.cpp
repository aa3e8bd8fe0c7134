// OutputFile: the target holds its old contents or the whole new file, never a part; devices
// are written directly; every failure is reported.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <sys/stat.h>

#include "docksight/io/output_file.hpp"
#include "file_size_limit.hpp"

using namespace docksight::core;

namespace {

QByteArray contents(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray("<missing>");
}

int hiddenPartials(const QTemporaryDir& dir) {
  return static_cast<int>(QDir(dir.path()).entryList({"*partial*"}, QDir::Files | QDir::Hidden).size());
}

}  // namespace

class TestOutputFile final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void appearsWholeAtCommit() {
    QTemporaryDir dir;
    const QString path = dir.filePath("results.csv");
    QFile old(path);
    QVERIFY(old.open(QIODevice::WriteOnly));
    old.write("old\n");
    old.close();
    QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadGroup));
    auto file = OutputFile::create(path.toStdString());
    QVERIFY2(file, file.isOk() ? "" : file.error().c_str());
    QVERIFY(file.value()->write("new 1\n"));
    QVERIFY(file.value()->flush());
    QCOMPARE(contents(path), QByteArray("old\n"));  // not yet
    QCOMPARE(hiddenPartials(dir), 1);
    QVERIFY(file.value()->write("new 2\n"));
    QVERIFY(file.value()->commit());
    QCOMPARE(contents(path), QByteArray("new 1\nnew 2\n"));
    QCOMPARE(hiddenPartials(dir), 0);
    struct stat status {};
    QCOMPARE(::stat(path.toLocal8Bit().constData(), &status), 0);
    QCOMPARE(status.st_mode & 0777, static_cast<mode_t>(0640));  // the replaced file's permissions
    QVERIFY(!file.value()->write("late\n"));
  }

  void droppedLeavesTheTargetAlone() {
    QTemporaryDir dir;
    const QString path = dir.filePath("kept.csv");
    QFile old(path);
    QVERIFY(old.open(QIODevice::WriteOnly));
    old.write("kept\n");
    old.close();
    {
      auto file = OutputFile::create(path.toStdString());
      QVERIFY(file);
      QVERIFY(file.value()->write("half a ro"));
    }
    QCOMPARE(contents(path), QByteArray("kept\n"));
    QCOMPARE(hiddenPartials(dir), 0);
    // A new file that never commits is never created.
    {
      auto file = OutputFile::create(dir.filePath("never.csv").toStdString());
      QVERIFY(file);
      QVERIFY(file.value()->write("x"));
    }
    QVERIFY(!QFile::exists(dir.filePath("never.csv")));
  }

  void devicesAreWrittenDirectly() {
    if (!QFile::exists("/dev/null") || !QFile::exists("/dev/full")) QSKIP("no /dev/null or /dev/full here");
    auto null = OutputFile::create("/dev/null");
    QVERIFY(null);
    QVERIFY(null.value()->write("gone\n"));
    QVERIFY(null.value()->commit());
    auto full = OutputFile::create("/dev/full");
    QVERIFY(full);
    (void)full.value()->write(std::string(1 << 16, 'x'));  // buffered, or already refused
    const Status committed = full.value()->commit();
    QVERIFY(!committed);
    QVERIFY2(committed.message().find("No space left") != std::string::npos, committed.message().c_str());
  }

  void refusals_data() {
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("reason");
    QTest::newRow("a directory") << "@dir" << "is a directory";
    QTest::newRow("no such directory") << "@dir/absent/results.csv" << "cannot create a file beside it";
    QTest::newRow("empty name") << "" << "needs a name";
  }
  void refusals() {
    QFETCH(QString, path);
    QFETCH(QString, reason);
    QTemporaryDir dir;
    path.replace("@dir", dir.path());
    const auto file = OutputFile::create(path.toStdString());
    QVERIFY(!file);
    QVERIFY2(QString::fromStdString(file.error()).contains(reason), file.error().c_str());
  }

  // A recording's files: every flush is in the file at once and stays there, whatever follows.
  void streamingKeepsWhatEachFlushHandedOver() {
    QTemporaryDir dir;
    const QString path = dir.filePath("frames.csv");
    {
      auto file = OutputFile::create(path.toStdString(), OutputMode::Streaming);
      QVERIFY2(file, file.isOk() ? "" : file.error().c_str());
      QVERIFY(file.value()->write("row 1\n"));
      QCOMPARE(contents(path), QByteArray());  // written, not flushed
      QVERIFY(file.value()->flush());
      QCOMPARE(contents(path), QByteArray("row 1\n"));
      QCOMPARE(file.value()->bytesFlushed(), std::uint64_t{6});
      QVERIFY(file.value()->write("row 2 (never flushed)\n"));
      QCOMPARE(hiddenPartials(dir), 0);  // in place, no temporary file
    }  // dropped as a crash would drop it
    QCOMPARE(contents(path), QByteArray("row 1\n"));
  }

  void streamingNeverOverwrites() {
    QTemporaryDir dir;
    const QString path = dir.filePath("results.csv");
    QFile old(path);
    QVERIFY(old.open(QIODevice::WriteOnly));
    old.write("earlier recording\n");
    old.close();
    const auto file = OutputFile::create(path.toStdString(), OutputMode::Streaming);
    QVERIFY(!file);
    QVERIFY2(QString::fromStdString(file.error()).contains("never overwritten"), file.error().c_str());
    QCOMPARE(contents(path), QByteArray("earlier recording\n"));
  }

  // A flush the disk cannot take whole leaves no part of itself: the file is cut back.
  void streamingFlushThatFailsLeavesNoPartialRow() {
    QTemporaryDir dir;
    const QString path = dir.filePath("results.csv");
    auto file = OutputFile::create(path.toStdString(), OutputMode::Streaming);
    QVERIFY(file);
    QVERIFY(file.value()->write("header\n"));
    QVERIFY(file.value()->flush());
    {
      FileSizeLimit full(10);
      QVERIFY(full.active());
      QVERIFY(file.value()->write("a row longer than the space left\n"));
      const Status flushed = file.value()->flush();
      QVERIFY(!flushed);
      QVERIFY2(QString::fromStdString(flushed.message()).contains(path), flushed.message().c_str());
    }
    QCOMPARE(contents(path), QByteArray("header\n"));
    QVERIFY(!file.value()->write("later\n"));  // the file stays failed
  }

  void sameFileSeesThroughNames() {
    QTemporaryDir dir;
    const std::string a = dir.filePath("a.csv").toStdString();
    QFile file(QString::fromStdString(a));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();
    QVERIFY(QFile::link(QString::fromStdString(a), dir.filePath("link.csv")));
    QVERIFY(sameFile(a, dir.filePath("link.csv").toStdString()));
    QVERIFY(sameFile(a, dir.filePath("./sub/../a.csv").toStdString()));
    QVERIFY(sameFile(dir.filePath("new.csv").toStdString(), dir.filePath("./new.csv").toStdString()));
    QVERIFY(!sameFile(a, dir.filePath("b.csv").toStdString()));
  }
};

QTEST_GUILESS_MAIN(TestOutputFile)
#include "tst_output_file.moc"
