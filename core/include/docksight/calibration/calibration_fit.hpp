#pragma once
// The least-squares fit of a calibration: the chosen camera parameters (and LED positions) that
// best reproject the associated LEDs at the true poses, over every frame of every sequence, with
// 1-sigma uncertainties ((J^T J)^-1 scaled by the residual variance) and outlier rejection: after
// each fit, observations with a residual beyond `reject_sigma` times the residual deviation are
// dropped and the fit is repeated until none is.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "docksight/calibration/calibration_frame.hpp"
#include "docksight/calibration/calibration_parameters.hpp"
#include "docksight/calibration/led_association.hpp"
#include "docksight/calibration/least_squares.hpp"
#include "docksight/camera_model.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

struct CalibrationFitOptions final {
  double reject_sigma = 4.0;     // per pixel component, in residual standard deviations
  int max_rejection_rounds = 8;  // fits at most; the last one rejects nothing more
  LeastSquaresOptions solver;
};

struct CalibrationFit final {
  CalibrationParameters parameters;
  CameraModel camera;             // the believed models with the fitted values and their deviations
  UuvModel uuv;
  Eigen::VectorXd values;         // in the order of parameters.list()
  Eigen::VectorXd sigmas;         // 1 sigma
  Eigen::MatrixXd covariance;
  double residual_sigma_px = 0.0;  // per pixel component, from the kept residuals
  std::vector<bool> kept;          // per observation: used by the final fit (false: rejected)
  std::size_t rejected = 0;
  int iterations = 0;              // over every round
  bool converged = false;
};

// Refused with the reason: fewer residuals than parameters plus one, a parameter the data do not
// constrain (named), a fit that leaves the models invalid.
Result<CalibrationFit> fitCalibration(const std::vector<CalibrationFrame>& frames,
                                      const std::vector<CalibrationObservation>& observations,
                                      const CameraModel& camera, const UuvModel& uuv,
                                      const CalibrationParameters& parameters, const CalibrationFitOptions& options);

}  // namespace docksight::core
