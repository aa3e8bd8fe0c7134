// camera.json: the JSON parser, then the camera model's field checks. An accepted camera must
// be usable: its size within the frame limits, and projecting and unprojecting through it must
// give finite pixels and rays or an explicit "none", never garbage; its uncertainty (when it has
// one) validates, and saving it reads back unchanged.
#include <cmath>

#include "docksight/camera_model.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto json = core::parseJsonObject(fuzz::bytes(data, size), "camera.json");
  if (!json) return 0;
  auto camera = core::cameraModelFromJson(json.value(), "camera.json");
  if (!camera) return 0;
  const core::CameraModel& model = camera.value();
  fuzz::require(model.width_px > 0 && model.height_px > 0, "accepted camera has a positive size");
  fuzz::require(double(model.width_px) * double(model.height_px) <= core::kMaxImagePixels,
                "accepted camera is within the pixel limit");
  fuzz::require(std::isfinite(model.fx_px) && std::isfinite(model.fy_px), "accepted focal lengths are finite");

  // Corners and centre of the image, and points ahead of the lens near and far.
  const Eigen::Vector2d pixels[] = {{0.0, 0.0}, {model.width_px - 1.0, model.height_px - 1.0},
                                    {model.width_px / 2.0, model.height_px / 2.0}};
  for (const auto& pixel : pixels) {
    if (auto ray = model.unproject(pixel)) {
      fuzz::require(ray->direction.allFinite() && ray->origin_m.allFinite(), "unprojected rays are finite");
    }
  }
  const Eigen::Vector3d points[] = {{0.5, 0.0, 0.0}, {20.0, 1.0, -1.0}, {3.0, -2.0, 2.0}};
  for (const auto& point : points) {
    if (auto pixel = model.project(point)) fuzz::require(pixel->allFinite(), "projected pixels are finite");
  }
  // A stated uncertainty is a usable one, and what is saved reads back the same.
  if (model.uncertainty) fuzz::require(!model.uncertainty->validate().has_value(), "an accepted uncertainty validates");
  const QJsonObject saved = core::cameraModelToJson(model);
  auto back = core::cameraModelFromJson(saved, "saved camera.json");
  fuzz::require(back.isOk(), "a saved camera loads back");
  fuzz::require(core::cameraModelToJson(back.value()) == saved, "a saved camera reads back unchanged");
  return 0;
}
