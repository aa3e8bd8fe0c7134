// The checkerboard scenario: the rendered board's corners are where CameraModel::project puts
// them (found by the same corner finder the calibration uses), the poses cover the field, and
// the run writes board.json and board_truth.csv that match its frames.
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include <opencv2/core.hpp>

#include "docksight/calibration/checkerboard_corners.hpp"
#include "docksight/io/csv.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/simulator/checkerboard_poses.hpp"
#include "docksight/simulator/checkerboard_renderer.hpp"
#include "docksight/simulator/checkerboard_run.hpp"
#include "simulator_test_support.hpp"

using namespace docksight;
using namespace docksight::core;

namespace {

CheckerboardPattern pattern25mm() {
  CheckerboardPattern pattern;
  pattern.square_m = 0.025;
  return pattern;
}

// Root mean square and largest distance between found and true corners, in whichever of the
// two orders the finder chose (it may start from either end of a board).
std::pair<double, double> cornerErrors(const std::vector<Eigen::Vector2d>& found,
                                       const std::vector<std::optional<Eigen::Vector2d>>& truth) {
  std::pair<double, double> best{1e9, 1e9};
  for (bool reversed : {false, true}) {
    double sum2 = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < found.size(); ++i) {
      const auto& t = truth[reversed ? truth.size() - 1 - i : i];
      const double e = t ? (found[i] - *t).norm() : 1e9;
      sum2 += e * e;
      largest = std::max(largest, e);
    }
    const double rms = std::sqrt(sum2 / static_cast<double>(found.size()));
    if (rms < best.first) best = {rms, largest};
  }
  return best;
}

}  // namespace

class TestCheckerboardRenderer final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void cornersAreWhereProjectPutsThem_data() {
    QTest::addColumn<QString>("camera_name");
    QTest::addColumn<double>("k1");
    QTest::addColumn<bool>("noise");
    QTest::newRow("flat port") << QString("flat port") << 0.0 << false;
    QTest::newRow("flat port, barrel lens, noise") << QString("flat port") << -0.05 << true;
    QTest::newRow("pinhole in air") << QString("pinhole") << 0.0 << true;
  }
  void cornersAreWhereProjectPutsThem() {
    QFETCH(QString, camera_name);
    QFETCH(double, k1);
    QFETCH(bool, noise);
    CameraModel camera = simtest::shippedCamera("camera-696x520");
    if (camera_name == "pinhole") camera.refraction.reset();
    camera.p0_px += 3.0;  // off centre, as a real sensor is
    camera.q0_px -= 2.0;
    if (k1 != 0.0) camera.distortion = BrownDistortion{{k1, 0.0, 0.0, 0.0, 0.0}};
    const CheckerboardPattern pattern = pattern25mm();
    CheckerboardRenderer renderer(camera, pattern);
    QVERIFY(!renderer.problem());
    auto poses = checkerboardPoses(camera, pattern, 5, 11);
    QVERIFY2(poses.isOk(), poses.error().c_str());
    for (std::size_t k = 0; k < poses->size(); ++k) {
      CheckerboardRenderRequest request;
      request.board_pose = poses.value()[k];
      request.conditions.noise = noise;
      request.frame_index = k;
      request.exposure_us = renderer.autoExposure_us(request);
      auto frame = renderer.render(request);
      QVERIFY2(frame.isOk(), frame.error().c_str());
      QCOMPARE(frame->image.cols, camera.width_px);
      QCOMPARE(frame->image.rows, camera.height_px);
      auto found = findCheckerboardCorners(frame->image, frame->significant_bits, pattern);
      QVERIFY2(found.isOk(), found.error().c_str());
      QVERIFY2(found.value().has_value(), qPrintable(QString("no board found in view %1").arg(k)));
      const auto [rms, largest] = cornerErrors(*found.value(), renderer.cornerPixels(request.board_pose));
      qInfo("view %zu: found corners %.3f px rms, %.3f px largest from project()", k, rms, largest);
      // Sub-pixel: what the finder and the sensor's noise leave, nothing systematic.
      QVERIFY2(rms < 0.1, qPrintable(QString::number(rms)));
      QVERIFY2(largest < 0.35, qPrintable(QString::number(largest)));
    }
  }

  void waterAndBoardLookRight() {
    const CameraModel camera = simtest::shippedCamera();
    const CheckerboardPattern pattern = pattern25mm();
    CheckerboardRenderer renderer(camera, pattern);
    CheckerboardRenderRequest request;
    request.board_pose = checkerboardPoses(camera, pattern, 5, 3).value()[4];  // the centre cell
    request.conditions.noise = false;
    const auto corners = renderer.cornerPixels(request.board_pose);
    // Square (0, 0) is black like the corner square (-1, -1); square (1, 0) is white.
    const int c = pattern.columns;
    const Eigen::Vector2d black = 0.5 * (*corners[0] + *corners[c + 1]);
    const Eigen::Vector2d white = 0.5 * (*corners[1] + *corners[c + 2]);
    const double black_nit = renderer.radiance_nit(*camera.unproject(black), request);
    const double white_nit = renderer.radiance_nit(*camera.unproject(white), request);
    const double water_nit = renderer.radiance_nit(*camera.unproject({2.0, camera.q0_px}), request);
    QVERIFY2(white_nit > 3.0 * black_nit, qPrintable(QString("%1 %2").arg(white_nit).arg(black_nit)));
    // The water's veil lifts the black squares above what black toner reflects.
    QVERIFY(black_nit > white_nit * kBoardBlackReflectance / kBoardWhiteReflectance);
    QVERIFY(water_nit > 0.0);
    // The same board farther away in the water has less contrast.
    CheckerboardRenderRequest far = request;
    far.board_pose.position_m *= 2.0;
    const auto far_corners = renderer.cornerPixels(far.board_pose);
    const double far_white = renderer.radiance_nit(*camera.unproject(0.5 * (*far_corners[1] + *far_corners[c + 2])), far);
    const double far_black = renderer.radiance_nit(*camera.unproject(0.5 * (*far_corners[0] + *far_corners[c + 1])), far);
    QVERIFY(far_white / far_black < white_nit / black_nit);
  }

  void sameRequestSamePixels() {
    const CameraModel camera = simtest::shippedCamera();
    CheckerboardRenderer renderer(camera, pattern25mm());
    CheckerboardRenderRequest request;
    request.board_pose = checkerboardPoses(camera, pattern25mm(), 1, 5).value()[0];
    request.exposure_us = renderer.autoExposure_us(request);
    auto one = renderer.render(request);
    auto two = renderer.render(request);
    QVERIFY(one.isOk() && two.isOk());
    QCOMPARE(cv::norm(one->image, two->image, cv::NORM_INF), 0.0);
    request.frame_index = 1;  // another frame: other noise
    auto three = renderer.render(request);
    QVERIFY(cv::norm(one->image, three->image, cv::NORM_INF) > 0.0);
  }

  void posesCoverTheFieldWithinTheLimits() {
    const CameraModel camera = simtest::shippedCamera();
    const CheckerboardPattern pattern = pattern25mm();
    const CheckerboardPoseLimits limits;
    auto poses = checkerboardPoses(camera, pattern, 18, 1, limits);
    QVERIFY2(poses.isOk(), poses.error().c_str());
    CheckerboardRenderer renderer(camera, pattern);
    bool corner_reached[2][2] = {{false, false}, {false, false}};
    double nearest_m = 1e9, farthest_m = 0.0;
    for (const Pose& pose : poses.value()) {
      const Eigen::Vector3d centre = pose.toCamera(pattern.centre_m());
      nearest_m = std::min(nearest_m, centre.x());
      farthest_m = std::max(farthest_m, centre.x());
      QVERIFY(centre.x() >= limits.min_range_m - 1e-9 && centre.x() <= limits.max_range_m + 1e-9);
      // The face tilted at most the limit from facing along the optical axis.
      const Eigen::Vector3d normal = pose.rotation().col(2);
      QVERIFY(std::acos(normal.x()) <= degToRad(limits.max_tilt_deg + limits.max_spin_deg) + 1e-9);
      for (const auto& pixel : renderer.cornerPixels(pose)) {
        QVERIFY(pixel && camera.contains(*pixel));
        const int column = pixel->x() < 0.2 * camera.width_px ? 0 : pixel->x() > 0.8 * camera.width_px ? 1 : -1;
        const int row = pixel->y() < 0.2 * camera.height_px ? 0 : pixel->y() > 0.8 * camera.height_px ? 1 : -1;
        if (column >= 0 && row >= 0) corner_reached[column][row] = true;
      }
    }
    for (int c = 0; c < 2; ++c)
      for (int r = 0; r < 2; ++r) QVERIFY2(corner_reached[c][r], qPrintable(QString("image corner %1,%2").arg(c).arg(r)));
    qInfo("board ranges %.2f to %.2f m", nearest_m, farthest_m);
    QVERIFY(nearest_m < 0.7);  // near views, where the port's parallax shows
    QVERIFY(farthest_m > 1.2);
  }

  void boardThatFitsNowhereIsRefused() {
    CheckerboardPattern huge;
    huge.square_m = 0.5;
    auto poses = checkerboardPoses(simtest::shippedCamera(), huge, 1, 1);
    QVERIFY(!poses.isOk());
    QVERIFY2(poses.error().find("fits nowhere") != std::string::npos, poses.error().c_str());
  }

  void badRequestsAreRefused() {
    const CameraModel camera = simtest::shippedCamera();
    CheckerboardRenderer renderer(camera, pattern25mm());
    CheckerboardRenderRequest request;
    request.board_pose.position_m = {1.0, 0.0, 0.0};
    request.exposure_us = 0.0;
    QVERIFY(!renderer.render(request).isOk());
    request.exposure_us = 1000.0;
    request.board_pose.roll_rad = std::nan("");
    QVERIFY(!renderer.render(request).isOk());
    CheckerboardPattern tiny;
    tiny.columns = 2;
    QVERIFY(CheckerboardRenderer(camera, tiny).problem().has_value());
  }

  void runWritesBoardAndTruth() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    CheckerboardRunOptions options;
    options.pattern = pattern25mm();
    options.out_directory = dir.filePath("board").toStdString();
    options.frames = 4;
    options.seed = 9;
    auto summary = runCheckerboardSimulation(options, simtest::shippedCamera(), simtest::shippedUuv());
    QVERIFY2(summary.isOk(), summary.error().c_str());
    QCOMPARE(summary->frames_written, std::size_t{4});

    auto reader = SequenceReader::open(options.out_directory);
    QVERIFY2(reader.isOk(), reader.error().c_str());
    QCOMPARE(reader.value()->frameCount(), std::size_t{4});
    auto board = loadCheckerboardPattern(options.out_directory + "/board.json");
    QVERIFY2(board.isOk(), board.error().c_str());
    QCOMPARE(board->columns, 9);
    QCOMPARE(board->rows, 6);
    QCOMPARE(board->square_m, 0.025);

    auto truth = readCsv(options.out_directory + "/board_truth.csv");
    QVERIFY2(truth.isOk(), truth.error().c_str());
    QCOMPARE(truth->columns, boardTruthColumns(options.pattern));
    QCOMPARE(truth->rows.size(), std::size_t{4});
    // Each row's corners are project() of its pose, and the board is found there in the frame.
    auto poses = checkerboardPoses(simtest::shippedCamera(), options.pattern, 4, 9);
    CheckerboardRenderer renderer(simtest::shippedCamera(), options.pattern);
    for (std::size_t k = 0; k < 4; ++k) {
      const auto expected = renderer.cornerPixels(poses.value()[k]);
      const auto& row = truth->rows[k];
      for (int i = 0; i < options.pattern.cornerCount(); ++i) {
        QVERIFY(std::abs(std::stod(row[static_cast<std::size_t>(7 + 2 * i)]) - expected[static_cast<std::size_t>(i)]->x()) < 1e-3);
        QVERIFY(std::abs(std::stod(row[static_cast<std::size_t>(8 + 2 * i)]) - expected[static_cast<std::size_t>(i)]->y()) < 1e-3);
      }
      auto frame = reader.value()->read(k);
      QVERIFY2(frame.isOk(), frame.error().c_str());
      auto found = findCheckerboardCorners(frame.value()->image, frame.value()->significant_bits, options.pattern);
      QVERIFY(found.isOk() && found.value());
      QVERIFY(cornerErrors(*found.value(), expected).first < 0.1);
    }
  }

  void boardJsonIsValidated_data() {
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<QString>("field");
    const QByteArray head = R"("format": "docksight-checkerboard", "version": 1, )";
    QTest::newRow("missing rows") << "{" + head + R"("columns": 9, "square_mm": 40})" << QString("rows");
    QTest::newRow("unknown key") << "{" + head + R"("columns": 9, "rows": 6, "square_mm": 40, "colour": 1})"
                                 << QString("colour");
    QTest::newRow("negative square") << "{" + head + R"("columns": 9, "rows": 6, "square_mm": -4})" << QString("square_mm");
    QTest::newRow("too few corners") << "{" + head + R"("columns": 2, "rows": 6, "square_mm": 40})" << QString("columns");
    QTest::newRow("other format") << QByteArray(R"({"format": "x", "version": 1, "columns": 9, "rows": 6, "square_mm": 40})")
                                  << QString("format");
  }
  void boardJsonIsValidated() {
    QFETCH(QByteArray, json);
    QFETCH(QString, field);
    QTemporaryDir dir;
    const QString path = dir.filePath("board.json");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(json);
    file.close();
    auto board = loadCheckerboardPattern(path.toStdString());
    QVERIFY(!board.isOk());
    QVERIFY2(board.error().find(field.toStdString()) != std::string::npos, board.error().c_str());
  }

  void patternTextIsChecked_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("square_mm");
    QTest::addColumn<bool>("accepted");
    const auto row = [](const char* name, const char* text, double square_mm, bool accepted) {
      QTest::newRow(name) << QString(text) << square_mm << accepted;
    };
    row("9x6", "9x6", 40.0, true);
    row("7X5", "7X5", 20.0, true);
    row("one number", "9", 40.0, false);
    row("three numbers", "9x6x2", 40.0, false);
    row("words", "nine by six", 40.0, false);
    row("too small", "2x6", 40.0, false);
    row("too large", "101x6", 40.0, false);
    row("zero square", "9x6", 0.0, false);
    row("negative square", "9x6", -40.0, false);
    row("nan square", "9x6", std::nan(""), false);
  }
  void patternTextIsChecked() {
    QFETCH(QString, text);
    QFETCH(double, square_mm);
    QFETCH(bool, accepted);
    auto pattern = checkerboardPatternFrom(text.toStdString(), square_mm);
    QCOMPARE(pattern.isOk(), accepted);
    if (!accepted) QVERIFY2(pattern.error().find("--pattern") != std::string::npos, pattern.error().c_str());
  }
};

QTEST_GUILESS_MAIN(TestCheckerboardRenderer)
#include "tst_checkerboard_renderer.moc"
