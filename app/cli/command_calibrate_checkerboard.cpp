// docksight-cli calibrate --checkerboard DIR --pattern 9x6 --square-mm S [--camera-out camera.json]
//                         [--model refractive|pinhole] [--water-index 1.33] [--focal equal|separate]
//                         [--json report.json]
// In-water calibration from views of a checkerboard through the flat port: OpenCV's pinhole fit
// and DockSight's refractive model, their parameters with uncertainties and their residuals.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonObject>

#include "commands.hpp"
#include "docksight/calibration/checkerboard_calibration.hpp"
#include "docksight/calibration/checkerboard_views.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/output_file.hpp"
#include "docksight/io/sequence.hpp"

namespace docksight::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kCommand = "calibrate";

QJsonObject residualsJson(const core::ResidualSummary& r) {
  return QJsonObject{{"points", static_cast<qint64>(r.points)},
                     {"rms_px", r.rms_px},
                     {"max_px", r.max_px},
                     {"edge_points", static_cast<qint64>(r.edge_points)},
                     {"edge_rms_px", r.edge_rms_px},
                     {"edge_max_px", r.edge_max_px}};
}

QJsonObject fitJson(const core::CameraFit& fit) {
  QJsonObject parameters;
  for (const auto& p : fit.parameters) {
    QJsonObject entry{{"value", p.value}, {"sigma", p.sigma}};
    if (p.fixed) entry.insert("fixed", true);
    parameters.insert(QString::fromStdString(p.name), entry);
  }
  QJsonArray view_rms;
  for (double rms : fit.view_rms_px) view_rms.append(rms);
  return QJsonObject{{"parameters", parameters},
                     {"residuals", residualsJson(fit.residuals)},
                     {"view_rms_px", view_rms},
                     {"iterations", fit.iterations},
                     {"camera", core::cameraModelToJson(fit.camera)}};
}

void printFit(const char* title, const core::CameraFit& fit) {
  std::printf("%s\n", title);
  for (const auto& p : fit.parameters) {
    if (p.fixed) std::printf("  %-16s %14.6g (fixed)\n", p.name.c_str(), p.value);
    else std::printf("  %-16s %14.6g +- %.3g\n", p.name.c_str(), p.value, p.sigma);
  }
  const auto& r = fit.residuals;
  std::printf("  residuals: rms %.3f px, max %.3f px over %zu corners; edge (outer %.0f %%, %zu corners): rms %.3f px, "
              "max %.3f px\n",
              r.rms_px, r.max_px, r.points, 100.0 * core::kEdgeBandFraction, r.edge_points, r.edge_rms_px,
              r.edge_max_px);
}

// Docking ranges at which the two fits are compared (the docking scenario's end, middle, start).
constexpr double kComparisonRanges_m[] = {2.0, 5.0, 10.0};

bool parseNumber(const QCommandLineParser& parser, const char* name, double& value) {
  bool ok = false;
  value = parser.value(name).toDouble(&ok);
  if (ok && std::isfinite(value)) return true;
  std::fprintf(stderr, "%s: --%s needs a number, got '%s'\n", kCommand, name, qPrintable(parser.value(name)));
  return false;
}

// An output may not overwrite what the calibration reads.
bool outputAllowed(const std::string& directory, const std::string& path, const char* option) {
  if (core::isSequenceFile(directory, path) || core::sameFile(path, (fs::path(directory) / "board.json").string()) ||
      core::sameFile(path, (fs::path(directory) / "board_truth.csv").string())) {
    std::fprintf(stderr, "%s: --%s %s is one of the input's own files\n", kCommand, option, path.c_str());
    return false;
  }
  return true;
}

}  // namespace

int runCheckerboardCalibrationCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Calibrate the camera in water from views of a checkerboard: OpenCV's pinhole fit, then the flat-port "
      "refractive model.");
  parser.addHelpOption();
  parser.addOption({"checkerboard", "Sequence directory (frames.csv) or folder of PNG/TIFF stills of the board.", "dir"});
  parser.addOption({"pattern", "Inner corners, COLUMNSxROWS (e.g. 9x6); default: the directory's board.json.", "CxR"});
  parser.addOption({"square-mm", "Side of a square in millimetres; default: the directory's board.json.", "mm"});
  parser.addOption({"camera-out", "Write the fitted camera.json here (validated by loading it back).", "file"});
  parser.addOption({"model", "refractive (default) or pinhole: the fit --camera-out writes.", "name", "refractive"});
  parser.addOption({"water-index", "Refractive index of the water, held fixed (default 1.33).", "n", "1.33"});
  parser.addOption({"focal", "equal (fx = fy, default) or separate.", "kind", "equal"});
  parser.addOption({"json", "Write the report (both fits, uncertainties, residuals) as JSON here.", "file"});
  parser.process(arguments);

  if (!parser.isSet("checkerboard")) {
    std::fprintf(stderr, "%s: --checkerboard DIR is required\n", kCommand);
    return 2;
  }
  const std::string directory = parser.value("checkerboard").toStdString();
  core::CheckerboardCalibrationOptions options;
  const QString model = parser.value("model");
  if (model == "refractive") options.model = core::CalibrationModel::Refractive;
  else if (model == "pinhole") options.model = core::CalibrationModel::Pinhole;
  else {
    std::fprintf(stderr, "%s: --model must be refractive or pinhole, got '%s'\n", kCommand, qPrintable(model));
    return 2;
  }
  const QString focal = parser.value("focal");
  if (focal != "equal" && focal != "separate") {
    std::fprintf(stderr, "%s: --focal must be equal or separate, got '%s'\n", kCommand, qPrintable(focal));
    return 2;
  }
  options.equal_focal = focal == "equal";
  if (!parseNumber(parser, "water-index", options.water_index)) return 2;
  if (!(options.water_index >= 1.0 && options.water_index <= 2.0)) {
    std::fprintf(stderr, "%s: --water-index must be 1 to 2, got %s\n", kCommand, qPrintable(parser.value("water-index")));
    return 2;
  }

  // The pattern: the options, or the board.json a simulated sequence carries.
  core::CheckerboardPattern pattern;
  const std::string board_file = (fs::path(directory) / "board.json").string();
  std::error_code error;
  if (parser.isSet("pattern") || parser.isSet("square-mm")) {
    if (!parser.isSet("pattern") || !parser.isSet("square-mm")) {
      std::fprintf(stderr, "%s: give both --pattern and --square-mm\n", kCommand);
      return 2;
    }
    double square_mm = 0.0;
    if (!parseNumber(parser, "square-mm", square_mm)) return 2;
    auto parsed = core::checkerboardPatternFrom(parser.value("pattern").toStdString(), square_mm);
    if (!parsed) {
      std::fprintf(stderr, "%s: %s\n", kCommand, parsed.error().c_str());
      return 2;
    }
    pattern = parsed.value();
  } else if (fs::exists(board_file, error)) {
    auto loaded = core::loadCheckerboardPattern(board_file);
    if (!loaded) {
      std::fprintf(stderr, "%s: %s\n", kCommand, loaded.error().c_str());
      return 1;
    }
    pattern = loaded.value();
  } else {
    std::fprintf(stderr, "%s: give --pattern COLUMNSxROWS and --square-mm (%s has no board.json)\n", kCommand,
                 directory.c_str());
    return 2;
  }
  const std::string camera_out = parser.value("camera-out").toStdString();
  const std::string json_out = parser.value("json").toStdString();
  if (!camera_out.empty() && !outputAllowed(directory, camera_out, "camera-out")) return 2;
  if (!json_out.empty() && !outputAllowed(directory, json_out, "json")) return 2;
  if (!camera_out.empty() && !json_out.empty() && core::sameFile(camera_out, json_out)) {
    std::fprintf(stderr, "%s: --camera-out and --json name the same file\n", kCommand);
    return 2;
  }

  auto frames = core::findCheckerboards(directory, pattern, [](std::size_t done, std::size_t total) {
    std::fprintf(stderr, "\r%s: searched %zu / %zu frames", kCommand, done, total);
    if (done == total) std::fputc('\n', stderr);
    return true;
  });
  if (!frames) {
    std::fprintf(stderr, "%s: %s\n", kCommand, frames.error().c_str());
    return 1;
  }
  const std::string board_text = pattern.patternText() + " (" + core::shortNumber(pattern.square_m * 1000.0) + " mm)";
  if (frames->views.empty()) {
    std::fprintf(stderr,
                 "%s: no %s board found in any of the %zu frames of %s (--pattern counts inner corners, "
                 "columns x rows: a board of 10 x 7 squares is 9x6)\n",
                 kCommand, board_text.c_str(), frames->frames_read, directory.c_str());
    return 1;
  }
  std::printf("board %s found in %zu of %zu frames", board_text.c_str(), frames->views.size(), frames->frames_read);
  if (!frames->without_board.empty()) {
    std::printf("; not in:");
    for (const auto& name : frames->without_board) std::printf(" %s;", name.c_str());
  }
  std::printf("\n");

  auto calibration =
      core::calibrateCheckerboard(frames->views, pattern, frames->width_px, frames->height_px, options);
  if (!calibration) {
    std::fprintf(stderr, "%s: %s: %s\n", kCommand, directory.c_str(), calibration.error().c_str());
    return 1;
  }
  printFit(options.equal_focal ? "pinhole (OpenCV calibrateCamera, fx = fy, distortion k1 k2 p1 p2 k3):"
                               : "pinhole (OpenCV calibrateCamera, distortion k1 k2 p1 p2 k3):",
           calibration->pinhole);
  if (calibration->refractive)
    printFit("refractive (flat port, exact Snell ray; k1 k2; water index fixed):", *calibration->refractive);

  QJsonArray disagreement;
  if (calibration->refractive) {
    std::printf("pinhole against refractive at the edge of the field (outer %.0f %%), docking ranges:\n",
                100.0 * core::kEdgeBandFraction);
    for (double range_m : kComparisonRanges_m) {
      const auto d = core::edgeDisagreement(calibration->refractive->camera, calibration->pinhole.camera, range_m);
      std::printf("  %4.1f m: rms %.3f px, max %.3f px\n", range_m, d.rms_px, d.max_px);
      disagreement.append(QJsonObject{{"range_m", range_m}, {"rms_px", d.rms_px}, {"max_px", d.max_px}});
    }
  }

  core::CameraModel camera = calibration->chosen().camera;
  camera.pixel_format = frames->camera ? frames->camera->pixel_format : frames->pixel_format;
  if (!camera_out.empty()) {
    if (core::Status saved = core::saveCameraModel(camera_out, camera); !saved) {
      std::fprintf(stderr, "%s: %s\n", kCommand, saved.message().c_str());
      return 1;
    }
    auto loaded = core::loadCameraModel(camera_out);
    if (!loaded) {
      std::fprintf(stderr, "%s: the camera written does not load back: %s\n", kCommand, loaded.error().c_str());
      return 1;
    }
    // Read back, it must image the board's corners where the fit does.
    const auto& fit = calibration->chosen();
    const auto again = core::reprojectionResiduals(loaded.value(), pattern, frames->views, fit.board_poses);
    if (std::abs(again.rms_px - fit.residuals.rms_px) > 1e-3) {
      std::fprintf(stderr, "%s: %s does not reproduce the fit (rms %.4f px, the fit's %.4f px)\n", kCommand,
                   camera_out.c_str(), again.rms_px, fit.residuals.rms_px);
      return 1;
    }
    std::printf("camera written to %s (%s model)\n", camera_out.c_str(), qPrintable(model));
  }
  if (!json_out.empty()) {
    QJsonArray without;
    for (const auto& name : frames->without_board) without.append(QString::fromStdString(name));
    QJsonObject report{{"format", "docksight-checkerboard-calibration"},
                       {"version", 1},
                       {"input", QString::fromStdString(directory)},
                       {"board", core::checkerboardPatternToJson(pattern)},
                       {"frames", static_cast<qint64>(frames->frames_read)},
                       {"views", static_cast<qint64>(frames->views.size())},
                       {"without_board", without},
                       {"edge_band_fraction", core::kEdgeBandFraction},
                       {"model", model},
                       {"pinhole", fitJson(calibration->pinhole)},
                       {"camera", core::cameraModelToJson(camera)}};
    if (calibration->refractive) {
      report.insert("refractive", fitJson(*calibration->refractive));
      report.insert("pinhole_vs_refractive_edge", disagreement);
    }
    if (core::Status written = core::writeJsonAtomically(json_out, report); !written) {
      std::fprintf(stderr, "%s: %s\n", kCommand, written.message().c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace docksight::cli
