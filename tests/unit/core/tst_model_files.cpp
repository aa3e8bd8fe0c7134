// camera.json and uuv.json: good files load, every kind of bad input is refused with a message
// naming the file, the field and the reason, and saving is atomic.
#include <QtTest>

#include <QJsonDocument>
#include <QTemporaryDir>

#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"

using namespace docksight::core;

namespace {

std::string writeText(const QTemporaryDir& dir, const QString& name, const QByteArray& text) {
  const QString path = dir.filePath(name);
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly)) qFatal("cannot write fixture");
  file.write(text);
  return path.toStdString();
}

const char* kGoodCamera = R"({"width": 696, "height": 520, "principal_point_px": [348.0, 260.0],
  "focal_px": 956.0, "distortion": {"model": "brown", "k": [-0.1, 0.01, 0.0, 0.0, 0.0]},
  "refraction": {"water_index": 1.33, "port_distance_m": 0.0459}, "pixel_format": "mono8"})";

}  // namespace

class TestModelFiles final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void goodCamera();
  void cameraWithFxFy();
  void badCamera_data();
  void badCamera();
  void cameraSaveRoundTrip();
  void shippedModelsLoad_data();
  void shippedModelsLoad();
  void badUuv_data();
  void badUuv();
  void uuvDefaults();
  void homingLed();
  void attitudeWindow();
  void saveIsAtomic();
  void modelsWithoutUncertaintyLoad();
  void cameraUncertaintyRoundTrip();
  void badCameraUncertainty_data();
  void badCameraUncertainty();
  void ledPositionSigma();
  void badLedPositionSigma_data();
  void badLedPositionSigma();
};

void TestModelFiles::goodCamera() {
  QTemporaryDir dir;
  const auto camera = loadCameraModel(writeText(dir, "camera.json", kGoodCamera));
  QVERIFY2(camera, camera.isOk() ? "" : camera.error().c_str());
  QCOMPARE(camera->width_px, 696);
  QCOMPARE(camera->fx_px, 956.0);
  QCOMPARE(camera->fy_px, 956.0);
  QVERIFY(camera->distortion);
  QCOMPARE(camera->distortion->k[0], -0.1);
  QVERIFY(camera->refraction);
  QCOMPARE(camera->refraction->port_distance_m, 0.0459);
}

void TestModelFiles::cameraWithFxFy() {
  QTemporaryDir dir;
  const auto camera = loadCameraModel(writeText(dir, "camera.json",
      R"({"width": 640, "height": 480, "principal_point_px": [320, 240], "focal_px": [700, 710]})"));
  QVERIFY(camera);
  QCOMPARE(camera->fx_px, 700.0);
  QCOMPARE(camera->fy_px, 710.0);
  QVERIFY(!camera->distortion);
  QVERIFY(!camera->refraction);
}

void TestModelFiles::badCamera_data() {
  QTest::addColumn<QByteArray>("json");
  QTest::addColumn<QString>("expected");
  QTest::newRow("missing width") << QByteArray(R"({"height": 520, "principal_point_px": [1, 1], "focal_px": 9})") << "'width' is missing";
  QTest::newRow("wrong type") << QByteArray(R"({"width": "696", "height": 520, "principal_point_px": [1, 1], "focal_px": 9})") << "'width' must be a number";
  QTest::newRow("out of range") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [1, 1], "focal_px": -9})") << "'focal_px'";
  QTest::newRow("unknown key") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [1, 1], "focal_px": 9, "fov": 3})") << "unknown key 'fov'";
  QTest::newRow("NaN is not JSON") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [NaN, 1], "focal_px": 9})") << "not valid JSON";
  QTest::newRow("short array") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [1], "focal_px": 9})") << "must have 2 elements";
  QTest::newRow("bad distortion model") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [1, 1], "focal_px": 9, "distortion": {"model": "fisheye", "k": [0,0,0,0,0]}})") << "\"brown\"";
  QTest::newRow("bad water index") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [1, 1], "focal_px": 9, "refraction": {"water_index": 3, "port_distance_m": 0}})") << "'water_index'";
  QTest::newRow("bad pixel format") << QByteArray(R"({"width": 696, "height": 520, "principal_point_px": [1, 1], "focal_px": 9, "pixel_format": "rgb24"})") << "'pixel_format'";
  QTest::newRow("not an object") << QByteArray("[1, 2]") << "top level must be a JSON object";
}

void TestModelFiles::badCamera() {
  QFETCH(QByteArray, json);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  const std::string path = writeText(dir, "camera.json", json);
  const auto camera = loadCameraModel(path);
  QVERIFY(!camera);
  const QString message = QString::fromStdString(camera.error());
  QVERIFY2(message.contains(expected), qPrintable(message));
  QVERIFY2(message.contains(QString::fromStdString(path)), qPrintable(message));
}

void TestModelFiles::cameraSaveRoundTrip() {
  QTemporaryDir dir;
  const auto camera = loadCameraModel(writeText(dir, "camera.json", kGoodCamera));
  QVERIFY(camera);
  const std::string copy = dir.filePath("copy.json").toStdString();
  QVERIFY(saveCameraModel(copy, camera.value()));
  const auto back = loadCameraModel(copy);
  QVERIFY(back);
  QCOMPARE(back->p0_px, camera->p0_px);
  QCOMPARE(back->distortion->k, camera->distortion->k);
  QCOMPARE(back->refraction->water_index, camera->refraction->water_index);
}

void TestModelFiles::shippedModelsLoad_data() {
  QTest::addColumn<QString>("file");
  QTest::newRow("camera 696") << "models/camera-696x520.json";
  QTest::newRow("camera 1392") << "models/camera-1392x1040.json";
}

void TestModelFiles::shippedModelsLoad() {
  QFETCH(QString, file);
  const auto camera = loadCameraModel(QString(DOCKSIGHT_RESOURCE_DIR "/%1").arg(file).toStdString());
  QVERIFY2(camera, camera.isOk() ? "" : camera.error().c_str());
  const auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY2(uuv, uuv.isOk() ? "" : uuv.error().c_str());
  QCOMPARE(uuv->leds.size(), std::size_t{5});
  QCOMPARE(uuv->leds[0].id, std::string("nose"));
  QCOMPARE(uuv->leds[0].position_m.x(), 0.75);
}

void TestModelFiles::badUuv_data() {
  QTest::addColumn<QByteArray>("json");
  QTest::addColumn<QString>("expected");
  QTest::newRow("no leds") << QByteArray(R"({"name": "x", "leds": []})") << "'leds'";
  QTest::newRow("duplicate id") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}, {"id": "a", "position_m": [1,0,0]}]})") << "appears twice";
  QTest::newRow("bad colour") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0], "colour": "purple"}]})") << "'colour'";
  QTest::newRow("bad flash code") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0], "flash_code": "10x1"}]})") << "'flash_code'";
  QTest::newRow("position size") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0]}]})") << "'position_m'";
  QTest::newRow("unknown led key") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0], "size": 1}]})") << "leds[0]: unknown key 'size'";
  QTest::newRow("negative hull") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "hull": {"length_m": -1, "radius_m": 0.1}})") << "'length_m'";
  QTest::newRow("comma in id") << QByteArray(R"({"leds": [{"id": "a,b", "position_m": [0,0,0]}]})") << "'id'";
  QTest::newRow("homing led not an led") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "homing_led": "b"})")
                                         << "homing_led 'b'";
  QTest::newRow("homing led not a string") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "homing_led": 1})")
                                           << "'homing_led'";
  QTest::newRow("attitude not an object") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "attitude": 30})")
                                          << "'attitude' must be an object";
  QTest::newRow("pitch window beyond 90") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "attitude": {"max_pitch_deg": 120}})")
                                          << "attitude: 'max_pitch_deg'";
  QTest::newRow("negative level sigma") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "attitude": {"level_sigma_deg": -1}})")
                                        << "attitude: 'level_sigma_deg'";
  QTest::newRow("unknown attitude key") << QByteArray(R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "attitude": {"max_heave_m": 1}})")
                                        << "attitude: unknown key 'max_heave_m'";
}

void TestModelFiles::badUuv() {
  QFETCH(QByteArray, json);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  const auto uuv = loadUuvModel(writeText(dir, "uuv.json", json));
  QVERIFY(!uuv);
  QVERIFY2(QString::fromStdString(uuv.error()).contains(expected), uuv.error().c_str());
}

void TestModelFiles::uuvDefaults() {
  QTemporaryDir dir;
  const auto uuv = loadUuvModel(writeText(dir, "uuv.json", R"({"leds": [{"id": "a", "position_m": [0.5, 0, 0]}]})"));
  QVERIFY(uuv);
  QVERIFY(uuv->leds[0].colour == LedColour::White);
  QVERIFY(uuv->leds[0].flash_code.empty());
  QVERIFY(uuv->leds[0].isOnInFrame(3));
}

// Homing steers on the named LED, else on the most forward one; the name survives a save.
void TestModelFiles::homingLed() {
  QTemporaryDir dir;
  const QByteArray leds = R"("leds": [{"id": "tail", "position_m": [-0.5, 0, 0]}, {"id": "bow", "position_m": [0.8, 0, 0]},
                                      {"id": "mast", "position_m": [0.1, 0, -0.3]}])";
  const auto unnamed = loadUuvModel(writeText(dir, "a.json", "{" + leds + "}"));
  QVERIFY(unnamed);
  QCOMPARE(unnamed->homingLedIndex(), std::size_t{1});
  const auto named = loadUuvModel(writeText(dir, "b.json", "{" + leds + R"(, "homing_led": "mast"})"));
  QVERIFY2(named, named.isOk() ? "" : named.error().c_str());
  QCOMPARE(named->homingLedIndex(), std::size_t{2});
  const std::string saved = dir.filePath("saved.json").toStdString();
  QVERIFY(saveUuvModel(saved, named.value()));
  const auto back = loadUuvModel(saved);
  QVERIFY(back);
  QCOMPARE(back->homing_led_id, std::string("mast"));
}

// A model without an attitude window assumes nothing; the shipped vehicle stays level and
// closes nose-on, the shipped ring says nothing; a window survives a save, a part of one takes
// "no limit" for the rest.
void TestModelFiles::attitudeWindow() {
  const auto ring = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/dock-ring-8white.json");
  QVERIFY2(ring, ring.isOk() ? "" : ring.error().c_str());
  QVERIFY(ring->attitude.limitsNothing());
  const auto vehicle = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY2(vehicle, vehicle.isOk() ? "" : vehicle.error().c_str());
  QCOMPARE(vehicle->attitude.max_roll_deg, 30.0);
  QCOMPARE(vehicle->attitude.max_pitch_deg, 30.0);
  QCOMPARE(vehicle->attitude.max_yaw_offset_deg, 90.0);
  QCOMPARE(vehicle->attitude.level_sigma_deg, 10.0);
  QTemporaryDir dir;
  const std::string saved = dir.filePath("saved.json").toStdString();
  QVERIFY(saveUuvModel(saved, vehicle.value()));
  const auto back = loadUuvModel(saved);
  QVERIFY(back);
  QCOMPARE(back->attitude.max_roll_deg, 30.0);
  QCOMPARE(back->attitude.level_sigma_deg, 10.0);
  const auto partial = loadUuvModel(
      writeText(dir, "partial.json", R"({"leds": [{"id": "a", "position_m": [0,0,0]}], "attitude": {"max_roll_deg": 20}})"));
  QVERIFY2(partial, partial.isOk() ? "" : partial.error().c_str());
  QCOMPARE(partial->attitude.max_roll_deg, 20.0);
  QCOMPARE(partial->attitude.max_pitch_deg, 90.0);
  QCOMPARE(partial->attitude.max_yaw_offset_deg, 180.0);
  QCOMPARE(partial->attitude.level_sigma_deg, 0.0);
  QVERIFY(!partial->attitude.limitsNothing());
}

void TestModelFiles::saveIsAtomic() {
  QTemporaryDir dir;
  const std::string path = writeText(dir, "camera.json", kGoodCamera);
  CameraModel bad;
  bad.fx_px = -1.0;  // invalid: refused before anything is written
  QVERIFY(!saveCameraModel(path, bad));
  QVERIFY(loadCameraModel(path));  // the old file is intact
  // A failing write (no such directory) leaves no partial file behind.
  QVERIFY(!writeFileAtomically(dir.filePath("missing/x.json").toStdString(), "{}"));
  QVERIFY(!QFile::exists(dir.filePath("missing/x.json")));
}

// Today's files carry no uncertainty: they load as unknown, and save without the new keys.
void TestModelFiles::modelsWithoutUncertaintyLoad() {
  QTemporaryDir dir;
  const auto camera = loadCameraModel(writeText(dir, "camera.json", kGoodCamera));
  QVERIFY(camera);
  QVERIFY(!camera->uncertainty);
  QVERIFY(!cameraModelToJson(camera.value()).contains("uncertainty"));
  const auto shipped = loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
  QVERIFY(shipped);
  QVERIFY(!shipped->uncertainty);
  const auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
  QVERIFY(uuv);
  for (const auto& led : uuv->leds) QVERIFY(!led.position_sigma_m);
  const QJsonObject json = uuvModelToJson(uuv.value());
  QVERIFY(!QJsonDocument(json).toJson().contains("position_sigma_m"));
}

void TestModelFiles::cameraUncertaintyRoundTrip() {
  QTemporaryDir dir;
  const QByteArray text = R"({"width": 696, "height": 520, "principal_point_px": [348.0, 260.0], "focal_px": 956.0,
    "refraction": {"water_index": 1.33, "port_distance_m": 0.0459},
    "uncertainty": {"fx_px": 0.8, "fy_px": 0.8, "p0_px": 0.3, "q0_px": 0.25, "k": [0.002, 0.004, null, null, null],
                    "port_distance_m": 0.001,
                    "fx_fy_p0_q0_covariance_px2": [[0.64, 0.64, 0.01, 0], [0.64, 0.64, 0.01, 0],
                                                   [0.01, 0.01, 0.09, 0], [0, 0, 0, 0.0625]]}})";
  const auto camera = loadCameraModel(writeText(dir, "camera.json", text));
  QVERIFY2(camera, camera.isOk() ? "" : camera.error().c_str());
  QVERIFY(camera->uncertainty);
  const CameraUncertainty& u = *camera->uncertainty;
  QCOMPARE(*u.fx_px, 0.8);
  QCOMPARE(*u.q0_px, 0.25);
  QCOMPARE(*u.distortion_k[1], 0.004);
  QVERIFY(!u.distortion_k[2]);
  QCOMPARE(*u.port_distance_m, 0.001);
  QVERIFY(u.intrinsics_covariance_px2);
  QCOMPARE((*u.intrinsics_covariance_px2)(2, 0), 0.01);
  const std::string copy = dir.filePath("copy.json").toStdString();
  QVERIFY(saveCameraModel(copy, camera.value()));
  const auto back = loadCameraModel(copy);
  QVERIFY2(back, back.isOk() ? "" : back.error().c_str());
  QCOMPARE(cameraModelToJson(back.value()), cameraModelToJson(camera.value()));
  QVERIFY(!back->uncertainty->distortion_k[4]);
  // A block with some deviations only: the rest stay unknown.
  const auto partial = loadCameraModel(writeText(dir, "partial.json",
      R"({"width": 640, "height": 480, "principal_point_px": [320, 240], "focal_px": 700, "uncertainty": {"p0_px": 1.5}})"));
  QVERIFY2(partial, partial.isOk() ? "" : partial.error().c_str());
  QVERIFY(!partial->uncertainty->fx_px);
  QCOMPARE(*partial->uncertainty->p0_px, 1.5);
  QVERIFY(!partial->uncertainty->intrinsics_covariance_px2);
}

void TestModelFiles::badCameraUncertainty_data() {
  QTest::addColumn<QByteArray>("uncertainty");
  QTest::addColumn<QString>("expected");
  QTest::newRow("not an object") << QByteArray("[1]") << "uncertainty must be an object";
  QTest::newRow("negative") << QByteArray(R"({"fx_px": -0.1})") << "uncertainty: 'fx_px'";
  QTest::newRow("not a number") << QByteArray(R"({"q0_px": "1"})") << "'q0_px' must be a number";
  QTest::newRow("unknown key") << QByteArray(R"({"skew": 0.1})") << "uncertainty: unknown key 'skew'";
  QTest::newRow("k size") << QByteArray(R"({"k": [0.1, 0.1]})") << "'k' must be an array of 5";
  QTest::newRow("k negative") << QByteArray(R"({"k": [0.1, -0.1, null, null, null]})") << "'k' element 1";
  QTest::newRow("covariance shape") << QByteArray(R"({"fx_fy_p0_q0_covariance_px2": [[1, 0], [0, 1]]})") << "4 rows of 4";
  QTest::newRow("covariance asymmetric")
      << QByteArray(R"({"fx_fy_p0_q0_covariance_px2": [[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})")
      << "symmetric";
  QTest::newRow("covariance negative variance")
      << QByteArray(R"({"fx_fy_p0_q0_covariance_px2": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})")
      << "negative variance";
  QTest::newRow("correlation beyond 1")
      << QByteArray(R"({"fx_fy_p0_q0_covariance_px2": [[1, 2, 0, 0], [2, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]})")
      << "correlation beyond";
  QTest::newRow("port without refraction") << QByteArray(R"({"port_distance_m": 0.001})") << "has no refraction";
}

void TestModelFiles::badCameraUncertainty() {
  QFETCH(QByteArray, uncertainty);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  const std::string path = writeText(dir, "camera.json",
      R"({"width": 640, "height": 480, "principal_point_px": [320, 240], "focal_px": 700, "uncertainty": )" + uncertainty + "}");
  const auto camera = loadCameraModel(path);
  QVERIFY(!camera);
  const QString message = QString::fromStdString(camera.error());
  QVERIFY2(message.contains(expected), qPrintable(message));
  QVERIFY2(message.contains(QString::fromStdString(path)), qPrintable(message));
}

// position_sigma_m: one deviation for all axes, or one per axis; saved as three.
void TestModelFiles::ledPositionSigma() {
  QTemporaryDir dir;
  const auto uuv = loadUuvModel(writeText(dir, "uuv.json",
      R"({"leds": [{"id": "a", "position_m": [0.5, 0, 0], "position_sigma_m": 0.002},
                   {"id": "b", "position_m": [-0.5, 0, 0], "position_sigma_m": [0.001, 0.002, 0.003]},
                   {"id": "c", "position_m": [0, 0.2, 0]}]})"));
  QVERIFY2(uuv, uuv.isOk() ? "" : uuv.error().c_str());
  QCOMPARE(*uuv->leds[0].position_sigma_m, Eigen::Vector3d(0.002, 0.002, 0.002));
  QCOMPARE(*uuv->leds[1].position_sigma_m, Eigen::Vector3d(0.001, 0.002, 0.003));
  QVERIFY(!uuv->leds[2].position_sigma_m);
  const std::string copy = dir.filePath("copy.json").toStdString();
  QVERIFY(saveUuvModel(copy, uuv.value()));
  const auto back = loadUuvModel(copy);
  QVERIFY(back);
  QCOMPARE(*back->leds[1].position_sigma_m, Eigen::Vector3d(0.001, 0.002, 0.003));
  QVERIFY(!back->leds[2].position_sigma_m);
}

void TestModelFiles::badLedPositionSigma_data() {
  QTest::addColumn<QByteArray>("sigma");
  QTest::addColumn<QString>("expected");
  QTest::newRow("negative") << QByteArray("-0.001") << "leds[0]: 'position_sigma_m'";
  QTest::newRow("negative element") << QByteArray("[0.001, -0.001, 0]") << "'position_sigma_m' element -0.001";
  QTest::newRow("two elements") << QByteArray("[0.001, 0.001]") << "must have 3 elements";
  QTest::newRow("string") << QByteArray(R"("1 mm")") << "'position_sigma_m' must be an array";
}

void TestModelFiles::badLedPositionSigma() {
  QFETCH(QByteArray, sigma);
  QFETCH(QString, expected);
  QTemporaryDir dir;
  const auto uuv = loadUuvModel(writeText(dir, "uuv.json",
      R"({"leds": [{"id": "a", "position_m": [0.5, 0, 0], "position_sigma_m": )" + sigma + "}]}"));
  QVERIFY(!uuv);
  QVERIFY2(QString::fromStdString(uuv.error()).contains(expected), uuv.error().c_str());
}

QTEST_GUILESS_MAIN(TestModelFiles)
#include "tst_model_files.moc"
