// `docksight-cli record --source aravis` against Aravis's fake GigE Vision camera, run as its own
// process on 127.0.0.1 (arv-fake-gv-camera-0.8, started here and stopped by its PID): the
// recording holds every frame asked for, with the live camera's metadata.
#include <QtTest>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <csignal>

#include <sys/types.h>

#include "docksight/io/csv.hpp"
#include "docksight/io/sequence.hpp"

namespace {

constexpr const char* kFakeCamera = "arv-fake-gv-camera-0.8";

}  // namespace

class TestRecordAravis final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void initTestCase();
  void cleanupTestCase();
  void recordsTheFramesAskedFor();

 private:
  QTemporaryDir work_;
  QProcess camera_;
};

void TestRecordAravis::initTestCase() {
  camera_.setProgram(kFakeCamera);
  camera_.setArguments({"-i", "127.0.0.1", "-s", "DOCKSIGHT-REC"});
  camera_.start();
  QVERIFY2(camera_.waitForStarted(10000), "arv-fake-gv-camera-0.8 did not start (aravis-tools installed?)");
}

void TestRecordAravis::cleanupTestCase() {
  if (camera_.state() != QProcess::NotRunning) {
    ::kill(static_cast<pid_t>(camera_.processId()), SIGTERM);
    if (!camera_.waitForFinished(5000)) {
      ::kill(static_cast<pid_t>(camera_.processId()), SIGKILL);
      camera_.waitForFinished(5000);
    }
  }
}

void TestRecordAravis::recordsTheFramesAskedFor() {
  const QString config = work_.filePath("aravis.json");
  QFile file(config);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(R"({"source": "aravis", "parameters": {"aravis": {"device": "127.0.0.1", "exposure_us": 2000}}})");
  file.close();
  const QString directory = work_.filePath("camera-recording");
  // The fake camera answers once its sockets are up: try again for a while, then give up.
  QProcess record;
  int exit_code = -1;
  QByteArray err;
  for (int attempt = 0; attempt < 10 && exit_code != 0; ++attempt) {
    QDir(directory).removeRecursively();
    record.start(DOCKSIGHT_BINARY_DIR "/bin/docksight-cli",
                 {"record", "--config", config, "--frames", "50", "--out", directory});
    QVERIFY(record.waitForFinished(120000));
    exit_code = record.exitStatus() == QProcess::NormalExit ? record.exitCode() : -2;
    err = record.readAllStandardError();
    if (exit_code != 0) QTest::qWait(500);
  }
  QVERIFY2(exit_code == 0, err.constData());

  auto reader = docksight::core::SequenceReader::open(directory.toStdString());
  QVERIFY2(reader, reader.isOk() ? "" : reader.error().c_str());
  QCOMPARE(reader.value()->frameCount(), std::size_t{50});
  for (std::size_t i = 0; i < 50; ++i) {
    auto frame = reader.value()->read(i);
    QVERIFY2(frame, frame.isOk() ? "" : frame.error().c_str());
    QCOMPARE(frame.value()->image.cols, reader.value()->camera().width_px);
    QVERIFY(frame.value()->exposure_us > 0.0);
  }
  auto results = docksight::core::readCsv((directory + "/results.csv").toStdString());
  QVERIFY(results);
  QCOMPARE(results->rows.size(), std::size_t{50});
  QFile manifest_file(directory + "/recording.json");
  QVERIFY(manifest_file.open(QIODevice::ReadOnly));
  const QJsonObject manifest = QJsonDocument::fromJson(manifest_file.readAll()).object();
  QCOMPARE(manifest.value("status").toString(), QString("complete"));
  QCOMPARE(manifest.value("source").toString(), QString("aravis"));
  QVERIFY(manifest.value("source_capabilities").toObject().value("live").toBool());
  QCOMPARE(manifest.value("frames").toObject().value("written").toInt(), 50);
}

QTEST_GUILESS_MAIN(TestRecordAravis)
#include "tst_record_aravis.moc"
