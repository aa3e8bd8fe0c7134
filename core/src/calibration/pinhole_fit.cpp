// The pinhole calibration: OpenCV's, as a checkerboard calibration is usually done.
#include <algorithm>
#include <cfloat>
#include <cmath>

#include <opencv2/calib3d.hpp>

#include "calibration_fits.hpp"

namespace docksight::core::calibration {

Eigen::Matrix3d openCvToCameraAxes() {
  Eigen::Matrix3d axes;
  axes << 0, 0, 1,  //
      1, 0, 0,      //
      0, 1, 0;
  return axes;
}

Result<CameraFit> fitPinhole(const std::vector<CheckerboardView>& views, const CheckerboardPattern& pattern,
                             int width_px, int height_px, bool equal_focal) {
  std::vector<std::vector<cv::Point3f>> board_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  for (const CheckerboardView& view : views) {
    std::vector<cv::Point3f> board;
    std::vector<cv::Point2f> image;
    for (int i = 0; i < pattern.cornerCount(); ++i) {
      const Eigen::Vector3d b = pattern.corner_m(i);
      board.emplace_back(static_cast<float>(b.x()), static_cast<float>(b.y()), 0.0f);
      const Eigen::Vector2d& p = view.corners_px[static_cast<std::size_t>(i)];
      image.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    board_points.push_back(std::move(board));
    image_points.push_back(std::move(image));
  }
  cv::Mat intrinsics = cv::Mat::eye(3, 3, CV_64F);  // with CALIB_FIX_ASPECT_RATIO only fx / fy = 1 is read
  cv::Mat distortion;
  std::vector<cv::Mat> rotations, translations;
  cv::Mat sigma_intrinsics, sigma_extrinsics, view_errors;
  const int flags = equal_focal ? cv::CALIB_FIX_ASPECT_RATIO : 0;
  try {
    cv::calibrateCamera(board_points, image_points, cv::Size(width_px, height_px), intrinsics, distortion, rotations,
                        translations, sigma_intrinsics, sigma_extrinsics, view_errors, flags,
                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, DBL_EPSILON));
  } catch (const cv::Exception& e) {
    return Status::error(std::string("the pinhole calibration failed: ") + e.what());
  }
  CameraFit fit;
  CameraModel& camera = fit.camera;
  camera = CameraModel(width_px, height_px, intrinsics.at<double>(0, 2), intrinsics.at<double>(1, 2),
                       intrinsics.at<double>(0, 0), intrinsics.at<double>(1, 1));
  BrownDistortion brown;
  for (int i = 0; i < 5 && i < static_cast<int>(distortion.total()); ++i)
    brown.k[static_cast<std::size_t>(i)] = distortion.at<double>(i);
  camera.distortion = brown;
  if (auto why = camera.validate()) return Status::error("the pinhole calibration gave an unusable camera: " + *why);

  auto sigma = [&](int index) {
    return index < static_cast<int>(sigma_intrinsics.total()) ? sigma_intrinsics.at<double>(index) : 0.0;
  };
  if (equal_focal) {
    // The fixed ratio leaves fx tied to fy: fy's deviation is the focal length's.
    fit.parameters.push_back({"focal_px", camera.fx_px, std::max(sigma(0), sigma(1)), false});
  } else {
    fit.parameters.push_back({"fx_px", camera.fx_px, sigma(0), false});
    fit.parameters.push_back({"fy_px", camera.fy_px, sigma(1), false});
  }
  fit.parameters.push_back({"p0_px", camera.p0_px, sigma(2), false});
  fit.parameters.push_back({"q0_px", camera.q0_px, sigma(3), false});
  const char* names[] = {"k1", "k2", "p1", "p2", "k3"};
  for (int i = 0; i < 5; ++i) fit.parameters.push_back({names[i], brown.k[static_cast<std::size_t>(i)], sigma(4 + i), false});

  const Eigen::Matrix3d axes = openCvToCameraAxes();
  for (std::size_t v = 0; v < views.size(); ++v) {
    cv::Mat rotation;
    cv::Rodrigues(rotations[v], rotation);
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    for (int i = 0; i < 3; ++i) {
      t(i) = translations[v].at<double>(i);
      for (int j = 0; j < 3; ++j) r(i, j) = rotation.at<double>(i, j);
    }
    fit.board_poses.push_back(Pose::fromRotation(axes * r, axes * t));
  }
  fit.residuals = reprojectionResiduals(camera, pattern, views, fit.board_poses, &fit.view_rms_px);
  return fit;
}

}  // namespace docksight::core::calibration
