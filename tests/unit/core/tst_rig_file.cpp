// rig.json: the shipped rig loads with each camera's model and mount; every kind of bad input
// is refused with a message naming the file, the field and the reason; mount transforms are
// exact inverses and agree with projecting through a mounted camera.
#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>

#include "docksight/io/json_file.hpp"
#include "docksight/io/rig_file.hpp"
#include "docksight/units.hpp"

using namespace docksight::core;

namespace {

std::string writeText(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) qFatal("cannot write fixture");
  file.write(text);
  return path.toStdString();
}

const char* kCamera = R"({"width": 696, "height": 520, "principal_point_px": [348.0, 260.0], "focal_px": 956.0})";

QByteArray rigWith(const QByteArray& camera_entry) {
  return R"({"cameras": [)" + camera_entry + "]}";
}

const QByteArray kGoodEntry = R"({"name": "left", "camera": "cam.json", "position_m": [0, -0.5, 0], "attitude_deg": [0, 0, 1]})";

}  // namespace

class TestRigFile final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void shippedRigLoads();
  void relativeCameraPathStartsAtTheRigFile();
  void badRig_data();
  void badRig();
  void roundTripThroughJson();
  void mountTransformsAreInverse();
  void mountedCameraSeesWhatTheTransformSays();
};

void TestRigFile::shippedRigLoads() {
  const auto rig = loadCameraRig(std::string(DOCKSIGHT_RESOURCE_DIR) + "/models/rig-2cam-1m.json");
  QVERIFY2(rig, rig.isOk() ? "" : rig.error().c_str());
  QCOMPARE(rig->cameras.size(), std::size_t{2});
  QCOMPARE(rig->cameras[0].name, std::string("port"));
  QCOMPARE(rig->cameras[1].name, std::string("starboard"));
  QCOMPARE(rig->cameras[0].camera.width_px, 696);
  QCOMPARE(rig->cameras[0].camera.height_px, 520);
  // 1 m apart across the docking axis, toed in by 1 deg each.
  QCOMPARE((rig->cameras[1].mount.position_m - rig->cameras[0].mount.position_m).norm(), 1.0);
  QVERIFY(std::abs(rig->cameras[0].mount.yaw_rad - degToRad(1.0)) < 1e-15);
  QVERIFY(std::abs(rig->cameras[1].mount.yaw_rad + degToRad(1.0)) < 1e-15);
  QCOMPARE(rig->indexOf("starboard"), 1);
  QCOMPARE(rig->indexOf("bow"), -1);
}

void TestRigFile::relativeCameraPathStartsAtTheRigFile() {
  QTemporaryDir dir;
  QVERIFY(QDir(dir.path()).mkpath("models"));
  writeText(dir, "models/cam.json", kCamera);
  const std::string path = writeText(dir, "rig.json", rigWith(R"({"name": "a", "camera": "models/cam.json",
      "position_m": [1, 2, 3], "attitude_deg": [10, -20, 30]})"));
  QVERIFY(QDir::setCurrent(QDir::rootPath()));  // the working directory must not matter
  const auto rig = loadCameraRig(path);
  QVERIFY2(rig, rig.isOk() ? "" : rig.error().c_str());
  QCOMPARE(rig->cameras[0].camera_file, std::string("models/cam.json"));
  QCOMPARE(rig->cameras[0].mount.position_m, Eigen::Vector3d(1, 2, 3));
  QVERIFY(std::abs(rig->cameras[0].mount.pitch_rad - degToRad(-20.0)) < 1e-15);
}

void TestRigFile::badRig_data() {
  QTest::addColumn<QByteArray>("text");
  QTest::addColumn<QString>("expected");  // a fragment of the message
  QTest::newRow("not json") << QByteArray("{") << "rig.json";
  QTest::newRow("unknown top key") << QByteArray(R"({"cameras": [], "baseline_m": 1})") << "baseline_m";
  QTest::newRow("no cameras") << QByteArray(R"({"name": "x"})") << "cameras";
  QTest::newRow("empty cameras") << QByteArray(R"({"cameras": []})") << "cameras";
  QTest::newRow("camera not object") << rigWith("3") << "cameras[0] must be an object";
  QTest::newRow("unknown camera key")
      << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 0], "fov": 1})")
      << "fov";
  QTest::newRow("missing name") << rigWith(R"({"camera": "cam.json", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 0]})")
                                << "name";
  QTest::newRow("name with slash")
      << rigWith(R"({"name": "a/b", "camera": "cam.json", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 0]})")
      << "names a directory";
  QTest::newRow("duplicate name") << rigWith(kGoodEntry + "," + kGoodEntry) << "cameras[1]: name: 'left' is used";
  QTest::newRow("missing camera file")
      << rigWith(R"({"name": "a", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 0]})") << "camera";
  QTest::newRow("camera file absent")
      << rigWith(R"({"name": "a", "camera": "nowhere.json", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 0]})")
      << "nowhere.json";
  QTest::newRow("position two values")
      << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0], "attitude_deg": [0, 0, 0]})")
      << "position_m";
  QTest::newRow("position far away")
      << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0, 1e6], "attitude_deg": [0, 0, 0]})")
      << "position_m";
  QTest::newRow("missing attitude") << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0, 0]})")
                                    << "attitude_deg";
  QTest::newRow("pitch beyond 90")
      << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0, 0], "attitude_deg": [0, 95, 0]})")
      << "pitch";
  QTest::newRow("yaw beyond 180")
      << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0, 0], "attitude_deg": [0, 0, 200]})")
      << "attitude_deg";
  QTest::newRow("attitude not numbers")
      << rigWith(R"({"name": "a", "camera": "cam.json", "position_m": [0, 0, 0], "attitude_deg": ["a", 0, 0]})")
      << "attitude_deg";
}

void TestRigFile::badRig() {
  QFETCH(QByteArray, text);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  writeText(dir, "cam.json", kCamera);
  const std::string path = writeText(dir, "rig.json", text);
  const auto rig = loadCameraRig(path);
  QVERIFY(!rig);
  const QString message = QString::fromStdString(rig.error());
  QVERIFY2(message.contains("rig.json"), qPrintable(message));
  QVERIFY2(message.contains(expected), qPrintable(message));
}

void TestRigFile::roundTripThroughJson() {
  QTemporaryDir dir;
  writeText(dir, "cam.json", kCamera);
  const std::string path = writeText(dir, "rig.json", R"({"name": "pair", "cameras": [)" + kGoodEntry + "]}");
  const auto rig = loadCameraRig(path);
  QVERIFY2(rig, rig.isOk() ? "" : rig.error().c_str());
  const std::string copy = dir.filePath("copy.json").toStdString();
  QVERIFY(writeJsonAtomically(copy, cameraRigToJson(rig.value())).isOk());
  const auto again = loadCameraRig(copy);
  QVERIFY2(again, again.isOk() ? "" : again.error().c_str());
  QCOMPARE(again->name, std::string("pair"));
  QCOMPARE(again->cameras[0].camera_file, std::string("cam.json"));
  QVERIFY((again->cameras[0].mount.position_m - rig->cameras[0].mount.position_m).norm() < 1e-15);
  QVERIFY(std::abs(again->cameras[0].mount.yaw_rad - rig->cameras[0].mount.yaw_rad) < 1e-15);
}

void TestRigFile::mountTransformsAreInverse() {
  Pose mount;
  mount.position_m = {0.3, -0.5, 0.1};
  mount.roll_rad = 0.05;
  mount.pitch_rad = -0.1;
  mount.yaw_rad = 0.2;
  Pose uuv;
  uuv.position_m = {12.0, 1.0, -0.5};
  uuv.roll_rad = 0.1;
  uuv.pitch_rad = 0.05;
  uuv.yaw_rad = 3.0;
  const Pose there = poseInCamera(mount, uuv);
  const Pose back = poseInCommon(mount, there);
  QVERIFY((back.position_m - uuv.position_m).norm() < 1e-12);
  QVERIFY((back.rotation() - uuv.rotation()).norm() < 1e-12);
}

void TestRigFile::mountedCameraSeesWhatTheTransformSays() {
  // An LED's camera point computed from the pose seen by the camera equals the common-frame
  // point brought into camera axes by the mount.
  Pose mount;
  mount.position_m = {0.0, 0.5, 0.0};
  mount.yaw_rad = degToRad(-1.0);
  Pose uuv;
  uuv.position_m = {13.0, 0.2, 0.1};
  uuv.yaw_rad = degToRad(180.0);
  const Eigen::Vector3d led_body(0.75, 0.0, 0.0);
  const Eigen::Vector3d common = uuv.toCamera(led_body);
  const Eigen::Vector3d in_camera = mount.rotation().transpose() * (common - mount.position_m);
  QVERIFY((poseInCamera(mount, uuv).toCamera(led_body) - in_camera).norm() < 1e-12);
  // The camera on the starboard side sees the UUV on the centreline to its left (mu < 0).
  QVERIFY(in_camera.y() < 0.0);
}

QTEST_GUILESS_MAIN(TestRigFile)
#include "tst_rig_file.moc"
