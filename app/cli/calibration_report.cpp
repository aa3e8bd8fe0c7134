#include "calibration_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <QJsonArray>

#include "docksight/io/model_files.hpp"

namespace docksight::cli {

namespace {

std::string selectionText(const core::CalibrationSelection& selection) {
  std::string text;
  const auto add = [&text](bool on, const char* name) {
    if (on) text += (text.empty() ? "" : ", ") + std::string(name);
  };
  add(selection.focal, "focal (fx and fy scaled together)");
  add(selection.principal_point, "principal_point");
  add(selection.distortion, "distortion (k1, k2)");
  add(selection.port, "port");
  add(selection.leds, "LED positions");
  return text;
}

void printCounts(const char* title, const core::AssociationCounts& counts) {
  std::printf("%s: %zu visible LEDs, %zu paired, %zu without a detection in the gate, %zu ambiguous, %zu not projected\n",
              title, counts.visible, counts.associated, counts.no_detection, counts.ambiguous, counts.not_projected);
}

QJsonObject countsJson(const core::AssociationCounts& counts) {
  return {{"visible", static_cast<qint64>(counts.visible)},
          {"paired", static_cast<qint64>(counts.associated)},
          {"no_detection", static_cast<qint64>(counts.no_detection)},
          {"ambiguous", static_cast<qint64>(counts.ambiguous)},
          {"not_projected", static_cast<qint64>(counts.not_projected)}};
}

QJsonObject summaryJson(const core::ResidualSummary& summary) {
  return {{"count", static_cast<qint64>(summary.count)}, {"rms_px", summary.rms_px}, {"max_px", summary.max_px}};
}

QJsonObject reportJson(const core::ResidualReport& report) {
  QJsonObject by_led;
  for (const auto& [id, summary] : report.by_led) by_led.insert(QString::fromStdString(id), summaryJson(summary));
  QJsonArray by_range;
  for (const auto& bin : report.by_range) {
    QJsonObject object = summaryJson(bin.summary);
    object.insert("range_low_m", bin.low_m);
    object.insert("range_high_m", bin.high_m);
    by_range.append(object);
  }
  return {{"overall", summaryJson(report.overall)}, {"by_led", by_led}, {"by_range", by_range}};
}

// The true models of the first input that holds them; each may be absent.
struct TrueModels {
  std::optional<core::CameraModel> camera;
  std::optional<core::UuvModel> uuv;
  std::string directory;
};

TrueModels trueModelsOf(const QStringList& directories) {
  TrueModels models;
  for (const QString& directory : directories) {
    const std::filesystem::path base(directory.toStdString());
    std::error_code error;
    const bool has_camera = std::filesystem::exists(base / "truth-camera.json", error);
    const bool has_uuv = std::filesystem::exists(base / "truth-uuv.json", error);
    if (!has_camera && !has_uuv) continue;
    models.directory = directory.toStdString();
    if (has_camera) {
      auto camera = core::loadCameraModel((base / "truth-camera.json").string());
      if (camera) models.camera = camera.value();
      else std::fprintf(stderr, "calibrate: (diagnostic skipped) %s\n", camera.error().c_str());
    }
    if (has_uuv) {
      auto uuv = core::loadUuvModel((base / "truth-uuv.json").string());
      if (uuv) models.uuv = uuv.value();
      else std::fprintf(stderr, "calibrate: (diagnostic skipped) %s\n", uuv.error().c_str());
    }
    break;
  }
  return models;
}

}  // namespace

void printCalibrationReport(const CalibrationInputs& inputs, const core::CameraModel& believed_camera,
                            const core::UuvModel& believed_uuv, const core::CalibrationResult& result,
                            const CalibrationTiming& timing) {
  const core::CalibrationFit& fit = result.fit;
  std::printf("calibrate: %lld input(s), %zu frames with truth (%zu without); fitting %s\n",
              static_cast<long long>(inputs.directories.size()), inputs.frames_with_truth, inputs.frames_without_truth,
              selectionText(inputs.selection).c_str());
  printCounts("Pairing through the believed models", result.first_association);
  printCounts("Pairing through the fitted models  ", result.association.counts);
  std::size_t kept = 0;
  for (bool k : fit.kept) kept += k;
  std::printf("Fit: %lld parameters, %zu observations kept, %zu rejected (residual beyond the --reject-sigma limit), "
              "residual sigma %.4f px per component, %d iterations%s\n",
              static_cast<long long>(fit.parameters.size()), kept, fit.rejected, fit.residual_sigma_px, fit.iterations,
              fit.converged ? ", converged" : ", NOT converged (iteration limit)");
  if (!result.unobserved_leds.empty()) {
    std::printf("LEDs not fitted (too few observations):");
    for (const auto& id : result.unobserved_leds) std::printf(" %s", id.c_str());
    std::printf("\n");
  }
  const Eigen::VectorXd believed = fit.parameters.valuesOf(believed_camera, believed_uuv);
  std::printf("\n%-22s %14s %14s %12s %14s\n", "parameter", "believed", "fitted", "1 sigma", "fitted-believed");
  for (Eigen::Index i = 0; i < fit.parameters.size(); ++i) {
    const auto& p = fit.parameters.list()[static_cast<std::size_t>(i)];
    std::printf("%-22s %14.6f %14.6f %12.6f %14.6f\n", p.name.c_str(), believed[i], fit.values[i], fit.sigmas[i],
                fit.values[i] - believed[i]);
  }
  if (fit.parameters.list().front().kind == core::CalibrationParameterKind::CalibrationConstant)
    std::printf("(focal: the calibration constant; fy = %.6f follows fx at the believed aspect ratio)\n",
                fit.camera.fy_px);
  std::printf("\nResiduals, RMS px        %10s %10s %8s\n", "believed", "fitted", "n");
  std::printf("%-24s %10.3f %10.3f %8zu\n", "all", result.believed.overall.rms_px, result.fitted.overall.rms_px,
              result.fitted.overall.count);
  for (std::size_t l = 0; l < result.fitted.by_led.size(); ++l)
    std::printf("LED %-20s %10.3f %10.3f %8zu\n", result.fitted.by_led[l].first.c_str(),
                result.believed.by_led[l].second.rms_px, result.fitted.by_led[l].second.rms_px,
                result.fitted.by_led[l].second.count);
  for (std::size_t b = 0; b < result.fitted.by_range.size() && b < result.believed.by_range.size(); ++b) {
    const auto& bin = result.fitted.by_range[b];
    char label[64];
    std::snprintf(label, sizeof label, "range %.0f-%.0f m", bin.low_m, bin.high_m);
    std::printf("%-24s %10.3f %10.3f %8zu\n", label, result.believed.by_range[b].summary.rms_px, bin.summary.rms_px,
                bin.summary.count);
  }
  std::printf("\nTime: detection %.2f s, association and fit %.3f s\n", timing.detection_s, timing.fit_s);
}

void printTruthDifferences(const QStringList& directories, const core::CameraModel& believed_camera,
                           const core::UuvModel& believed_uuv, const core::CalibrationResult& result) {
  const TrueModels truth = trueModelsOf(directories);
  if (!truth.camera && !truth.uuv) return;
  const core::CalibrationFit& fit = result.fit;
  std::printf("\nAgainst the true models of %s (a diagnostic: the fit never reads them)\n", truth.directory.c_str());
  std::printf("%-22s %14s %14s %14s %10s\n", "parameter", "true", "believed-true", "fitted-true", "in sigmas");
  const Eigen::VectorXd believed = fit.parameters.valuesOf(believed_camera, believed_uuv);
  for (Eigen::Index i = 0; i < fit.parameters.size(); ++i) {
    const auto& p = fit.parameters.list()[static_cast<std::size_t>(i)];
    std::optional<double> true_value;
    if (p.kind == core::CalibrationParameterKind::LedAxis) {
      if (truth.uuv) {
        const auto index = truth.uuv->indexOf(believed_uuv.leds[p.led_index].id);
        if (index) true_value = truth.uuv->leds[*index].position_m[p.axis];
      }
    } else if (truth.camera) {
      const core::CameraModel& c = *truth.camera;
      switch (p.kind) {
        case core::CalibrationParameterKind::CalibrationConstant: true_value = c.fx_px; break;
        case core::CalibrationParameterKind::P0: true_value = c.p0_px; break;
        case core::CalibrationParameterKind::Q0: true_value = c.q0_px; break;
        case core::CalibrationParameterKind::K1: true_value = c.distortion ? c.distortion->k[0] : 0.0; break;
        case core::CalibrationParameterKind::K2: true_value = c.distortion ? c.distortion->k[1] : 0.0; break;
        case core::CalibrationParameterKind::PortDistance:
          if (c.refraction) true_value = c.refraction->port_distance_m;
          break;
        case core::CalibrationParameterKind::LedAxis: break;
      }
    }
    if (!true_value) continue;
    const double error = fit.values[i] - *true_value;
    std::printf("%-22s %14.6f %14.6f %14.6f %10.2f\n", p.name.c_str(), *true_value, believed[i] - *true_value, error,
                fit.sigmas[i] > 0.0 ? error / fit.sigmas[i] : std::nan(""));
  }
  if (truth.camera && fit.parameters.list().front().kind == core::CalibrationParameterKind::CalibrationConstant)
    std::printf("calibration constant: believed %+.3f %%, fitted %+.3f %% of the true fx\n",
                100.0 * (believed_camera.fx_px / truth.camera->fx_px - 1.0),
                100.0 * (fit.camera.fx_px / truth.camera->fx_px - 1.0));
}

QJsonObject calibrationReportJson(const CalibrationInputs& inputs, const core::CameraModel& believed_camera,
                                  const core::UuvModel& believed_uuv, const core::CalibrationResult& result,
                                  const CalibrationTiming& timing) {
  const core::CalibrationFit& fit = result.fit;
  const Eigen::VectorXd believed = fit.parameters.valuesOf(believed_camera, believed_uuv);
  QJsonArray parameters;
  for (Eigen::Index i = 0; i < fit.parameters.size(); ++i)
    parameters.append(QJsonObject{{"name", QString::fromStdString(fit.parameters.list()[static_cast<std::size_t>(i)].name)},
                                  {"believed", believed[i]},
                                  {"fitted", fit.values[i]},
                                  {"sigma", fit.sigmas[i]}});
  std::size_t kept = 0;
  for (bool k : fit.kept) kept += k;
  QJsonArray unobserved;
  for (const auto& id : result.unobserved_leds) unobserved.append(QString::fromStdString(id));
  return {{"inputs", QJsonArray::fromStringList(inputs.directories)},
          {"fitted_terms", QString::fromStdString(selectionText(inputs.selection))},
          {"frames_with_truth", static_cast<qint64>(inputs.frames_with_truth)},
          {"frames_without_truth", static_cast<qint64>(inputs.frames_without_truth)},
          {"pairing_believed", countsJson(result.first_association)},
          {"pairing_fitted", countsJson(result.association.counts)},
          {"observations_kept", static_cast<qint64>(kept)},
          {"observations_rejected", static_cast<qint64>(fit.rejected)},
          {"residual_sigma_px", fit.residual_sigma_px},
          {"iterations", fit.iterations},
          {"converged", fit.converged},
          {"parameters", parameters},
          {"leds_not_fitted", unobserved},
          {"residuals_believed", reportJson(result.believed)},
          {"residuals_fitted", reportJson(result.fitted)},
          {"detection_s", timing.detection_s},
          {"fit_s", timing.fit_s}};
}

}  // namespace docksight::cli
