#include "docksight/simulator/checkerboard_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "docksight/simulator/simulator.hpp"
#include "electron_image.hpp"
#include "optics.hpp"
#include "random.hpp"
#include "sensor_model.hpp"
#include "water_model.hpp"

namespace docksight::core {

namespace {

// Irradiance on a board facing the camera, over pi times the water's horizontal radiance:
// daylight comes mostly from above, so a board lit by it is brighter than the water seen
// sideways. A board tilted up gets more, one tilted down less (by kBoardUpwardGain).
constexpr double kBoardIlluminationRatio = 3.0;
constexpr double kBoardUpwardGain = 0.4;
// The unprinted back of the board, should a pose show it.
constexpr double kBoardBackReflectance = 0.3;
// Sub-samples per side in a pixel the pattern's edges cross.
constexpr int kEdgeSupersampling = 4;
constexpr std::uint64_t kCheckerboardNoiseStream = 11;

enum class Surface : std::int8_t { Nothing = 0, Water, White, Black, Back };

struct Hit final {
  Surface surface = Surface::Nothing;
  double radiance_nit = 0.0;
};

// Everything a frame's rays share.
struct BoardView final {
  Eigen::Matrix3d rotation;     // board axes to camera axes
  Eigen::Vector3d position_m;   // board origin in camera axes
  Eigen::Vector3d normal;       // board z in camera axes
  double white_nit = 0.0;       // radiance of the white squares before the water path
  double attenuation_per_m = 0.0;
  const SceneConditions* conditions = nullptr;
};

BoardView viewOf(const CheckerboardRenderRequest& request) {
  BoardView view;
  view.rotation = request.board_pose.rotation();
  view.position_m = request.board_pose.position_m;
  view.normal = view.rotation.col(2);
  view.conditions = &request.conditions;
  view.attenuation_per_m = std::max(request.conditions.attenuation_per_m, 0.0);
  // The printed face looks along -z; with a level camera "up" is -nu, so R(2,2) is how much
  // the face looks up.
  const double facing_up = std::clamp(view.rotation(2, 2), -1.0, 1.0);
  const double horizontal_nit = simulator::backgroundRadiance_nit(request.conditions, 0.0);
  view.white_nit = kBoardWhiteReflectance * kBoardIlluminationRatio * horizontal_nit *
                   std::max(0.0, 1.0 - kBoardUpwardGain + kBoardUpwardGain * facing_up);
  return view;
}

double waterRadiance_nit(const BoardView& view, const Ray& ray) {
  return simulator::backgroundRadiance_nit(*view.conditions, -std::asin(std::clamp(ray.direction.z(), -1.0, 1.0)));
}

Surface printedSurface(const CheckerboardPattern& pattern, double x_m, double y_m) {
  if (x_m < pattern.minX_m() || x_m > pattern.maxX_m() || y_m < pattern.minY_m() || y_m > pattern.maxY_m())
    return Surface::Water;
  const auto column = static_cast<long>(std::floor(x_m / pattern.square_m));
  const auto row = static_cast<long>(std::floor(y_m / pattern.square_m));
  const bool in_squares = column >= -1 && column <= pattern.columns - 1 && row >= -1 && row <= pattern.rows - 1;
  if (!in_squares) return Surface::White;  // the border
  return ((column + row) % 2 + 2) % 2 == 0 ? Surface::Black : Surface::White;
}

Hit trace(const CheckerboardPattern& pattern, const BoardView& view, const Ray& ray) {
  const double water_nit = waterRadiance_nit(view, ray);
  const double along = ray.direction.dot(view.normal);
  if (std::abs(along) < 1e-12) return {Surface::Water, water_nit};
  const double distance_m = (view.position_m - ray.origin_m).dot(view.normal) / along;
  if (!(distance_m > 0.0)) return {Surface::Water, water_nit};
  const Eigen::Vector3d board = view.rotation.transpose() * (ray.origin_m + distance_m * ray.direction - view.position_m);
  Surface surface = printedSurface(pattern, board.x(), board.y());
  if (surface == Surface::Water) return {Surface::Water, water_nit};
  double reflected_nit = 0.0;
  if (along < 0.0) {  // the ray meets the board from behind the printed face
    surface = Surface::Back;
    reflected_nit = view.white_nit * kBoardBackReflectance / kBoardWhiteReflectance;
  } else {
    reflected_nit = surface == Surface::White ? view.white_nit
                                              : view.white_nit * kBoardBlackReflectance / kBoardWhiteReflectance;
  }
  // Beer-Lambert over the water path, and the water's own light scattered into the path.
  const double transmitted = std::exp(-view.attenuation_per_m * distance_m);
  return {surface, reflected_nit * transmitted + water_nit * (1.0 - transmitted)};
}

Hit traceSample(const CameraModel& camera, const CheckerboardPattern& pattern, const BoardView& view, double x_px,
                double y_px) {
  const auto ray = camera.unproject(Eigen::Vector2d(x_px, y_px));
  if (!ray) return {};  // beyond what the lens images: dark
  return trace(pattern, view, *ray);
}

}  // namespace

CheckerboardRenderer::CheckerboardRenderer(CameraModel camera, CheckerboardPattern pattern)
    : camera_(std::move(camera)), pattern_(pattern) {}

std::optional<std::string> CheckerboardRenderer::problem() const {
  if (auto why = camera_.validate()) return "camera model: " + *why;
  if (auto why = pattern_.validate()) return "checkerboard: " + *why;
  return std::nullopt;
}

std::vector<std::optional<Eigen::Vector2d>> CheckerboardRenderer::cornerPixels(const Pose& board_pose) const {
  std::vector<std::optional<Eigen::Vector2d>> pixels;
  pixels.reserve(static_cast<std::size_t>(pattern_.cornerCount()));
  for (int i = 0; i < pattern_.cornerCount(); ++i) pixels.push_back(camera_.project(board_pose.toCamera(pattern_.corner_m(i))));
  return pixels;
}

double CheckerboardRenderer::radiance_nit(const Ray& ray, const CheckerboardRenderRequest& request) const {
  return trace(pattern_, viewOf(request), ray).radiance_nit;
}

double CheckerboardRenderer::autoExposure_us(const CheckerboardRenderRequest& request, double white_fraction) const {
  const BoardView view = viewOf(request);
  const Eigen::Vector3d centre = request.board_pose.toCamera(pattern_.centre_m());
  const double distance_m = std::max(0.0, centre.norm() - (camera_.refraction ? camera_.refraction->port_distance_m : 0.0));
  const double transmitted = std::exp(-view.attenuation_per_m * distance_m);
  const double water_nit = simulator::backgroundRadiance_nit(request.conditions, 0.0);
  const double white_nit = view.white_nit * transmitted + water_nit * (1.0 - transmitted);
  const double rate_e_per_s = simulator::extendedSourceRate_e_per_s(white_nit, 1.0 / (camera_.fx_px * camera_.fy_px)) *
                              std::pow(10.0, request.gain_db / 20.0);
  if (!(rate_e_per_s > 0.0)) return SceneRenderer::kMaxExposure_us;
  const double exposure_us = white_fraction * simulator::kFullWell_e / rate_e_per_s * 1e6;
  return std::round(std::clamp(exposure_us, SceneRenderer::kMinExposure_us, SceneRenderer::kMaxExposure_us));
}

Result<Frame> CheckerboardRenderer::render(const CheckerboardRenderRequest& request) const {
  if (auto why = problem()) return Status::error(*why);
  if (!request.board_pose.isFinite()) return Status::error("board pose is not finite");
  if (auto why = request.conditions.validate(0)) return Status::error("scene conditions: " + *why);
  if (!(std::isfinite(request.exposure_us) && request.exposure_us >= SceneRenderer::kMinExposure_us &&
        request.exposure_us <= SceneRenderer::kMaxExposure_us))
    return Status::error("exposure_us must be between 1 us and 2 s, got " + shortNumber(request.exposure_us));
  if (!(std::isfinite(request.gain_db) && request.gain_db >= 0.0 && request.gain_db <= simulator::kMaxGain_db))
    return Status::error("gain_db must be between 0 and " + shortNumber(simulator::kMaxGain_db) + " dB, got " +
                         shortNumber(request.gain_db));

  const BoardView view = viewOf(request);
  const int width = camera_.width_px;
  const int height = camera_.height_px;
  // The pixel grid's corners first (pixel centres are at whole coordinates): a pixel whose
  // neighbourhood of corners sees one surface is smooth and takes their mean; one that an edge
  // or a corner of the pattern crosses is supersampled.
  const int nodes_x = width + 1;
  const int nodes_y = height + 1;
  std::vector<float> node_nit(static_cast<std::size_t>(nodes_x) * static_cast<std::size_t>(nodes_y));
  std::vector<Surface> node_surface(node_nit.size());
  for (int j = 0; j < nodes_y; ++j) {
    for (int i = 0; i < nodes_x; ++i) {
      const Hit hit = traceSample(camera_, pattern_, view, i - 0.5, j - 0.5);
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(nodes_x) + static_cast<std::size_t>(i);
      node_nit[k] = static_cast<float>(hit.radiance_nit);
      node_surface[k] = hit.surface;
    }
  }
  auto node = [&](int i, int j) {
    return static_cast<std::size_t>(std::clamp(j, 0, nodes_y - 1)) * static_cast<std::size_t>(nodes_x) +
           static_cast<std::size_t>(std::clamp(i, 0, nodes_x - 1));
  };
  const double exposure_s = request.exposure_us * 1e-6;
  const auto electrons_per_nit =
      static_cast<float>(simulator::extendedSourceRate_e_per_s(1.0, 1.0 / (camera_.fx_px * camera_.fy_px)) * exposure_s);
  cv::Mat1f electrons(height, width);
  for (int y = 0; y < height; ++y) {
    float* out = electrons.ptr<float>(y);
    for (int x = 0; x < width; ++x) {
      // The 4 x 4 corners around the pixel: two lines of the pattern crossing inside one
      // pixel can leave its own four corners on one colour, never this wider ring.
      const Surface first = node_surface[node(x, y)];
      bool uniform = true;
      for (int j = y - 1; j <= y + 2 && uniform; ++j)
        for (int i = x - 1; i <= x + 2 && uniform; ++i) uniform = node_surface[node(i, j)] == first;
      double nit = 0.0;
      if (uniform) {
        nit = 0.25 * (node_nit[node(x, y)] + node_nit[node(x + 1, y)] + node_nit[node(x, y + 1)] +
                      node_nit[node(x + 1, y + 1)]);
      } else {
        for (int b = 0; b < kEdgeSupersampling; ++b)
          for (int a = 0; a < kEdgeSupersampling; ++a)
            nit += traceSample(camera_, pattern_, view, x - 0.5 + (a + 0.5) / kEdgeSupersampling,
                               y - 0.5 + (b + 0.5) / kEdgeSupersampling)
                       .radiance_nit;
        nit /= kEdgeSupersampling * kEdgeSupersampling;
      }
      out[x] = static_cast<float>(nit) * electrons_per_nit;
    }
  }
  cv::GaussianBlur(electrons, electrons, cv::Size(0, 0), simulator::kOpticsBlurSigma_px, 0.0, cv::BORDER_REPLICATE);

  simulator::ElectronImage image;
  image.reset(width, height);
  int x0 = 0, y0 = 0, x1 = width, y1 = height;
  image.claim(x0, y0, x1, y1);
  for (int y = 0; y < height; ++y) std::copy_n(electrons.ptr<float>(y), width, image.addedRow(y));
  simulator::SensorReadout readout;
  readout.exposure_s = exposure_s;
  readout.gain_db = request.gain_db;
  readout.bit_depth = request.conditions.bit_depth;
  readout.noise = request.conditions.noise;
  readout.analogue_interlaced = request.conditions.analogue_interlaced;
  readout.noise_seed = simulator::streamSeed(request.seed, request.frame_index, kCheckerboardNoiseStream);

  Frame frame;
  frame.image = simulator::readOut(image, readout);
  if (camera_.pixel_format == PixelFormat::Bgr8 && frame.image.type() == CV_8UC1)
    cv::cvtColor(frame.image, frame.image, cv::COLOR_GRAY2BGR);
  frame.sequence = request.frame_index;
  frame.timestamp_ns = request.timestamp_ns;
  frame.exposure_us = request.exposure_us;
  frame.gain_db = request.gain_db;
  frame.significant_bits = request.conditions.analogue_interlaced ? 8 : request.conditions.bit_depth;
  return frame;
}

}  // namespace docksight::core
