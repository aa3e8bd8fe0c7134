#pragma once
// What docksight-cli calibrate prints and writes as JSON: the fitted values with their 1-sigma
// uncertainties, the association and rejection counts, the residuals before and after, and,
// when an input holds the true models it was rendered with (truth-camera.json,
// truth-uuv.json), the fitted-minus-true differences.
#include <cstddef>

#include <QJsonObject>
#include <QStringList>

#include "docksight/calibration/calibration.hpp"

namespace docksight::cli {

struct CalibrationInputs {
  QStringList directories;
  std::size_t frames_with_truth = 0;
  std::size_t frames_without_truth = 0;
  core::CalibrationSelection selection;  // what was asked to be fitted
};

struct CalibrationTiming {
  double detection_s = 0.0;  // running the detectors over every input
  double fit_s = 0.0;        // association and fitting
};

void printCalibrationReport(const CalibrationInputs& inputs, const core::CameraModel& believed_camera,
                            const core::UuvModel& believed_uuv, const core::CalibrationResult& result,
                            const CalibrationTiming& timing);

// Nothing when no input holds truth-camera.json or truth-uuv.json.
void printTruthDifferences(const QStringList& directories, const core::CameraModel& believed_camera,
                           const core::UuvModel& believed_uuv, const core::CalibrationResult& result);

QJsonObject calibrationReportJson(const CalibrationInputs& inputs, const core::CameraModel& believed_camera,
                                  const core::UuvModel& believed_uuv, const core::CalibrationResult& result,
                                  const CalibrationTiming& timing);

}  // namespace docksight::cli
