#pragma once
// The report's exposure rule (ALGORITHMS section 5): when the largest threshold blob is under
// the low area, exposure goes up by the step; over the high area, down by the step; within the
// limits. Defaults: 40 px, 70 px, 20 %.
#include "docksight/tracking/exposure_controller.hpp"

namespace docksight::core {

// Filled from the tracker's parameters (tracker_settings.cpp declares each one and its default).
struct ReportExposureSettings final {
  double low_area_px{};
  double high_area_px{};
  double step_fraction{};  // up: x (1 + step); down: x (1 - step)

  bool operator==(const ReportExposureSettings&) const = default;
};

class ReportExposureController final : public ExposureController {
 public:
  explicit ReportExposureController(ReportExposureSettings settings);

  std::string id() const override { return "report"; }
  double targetLowAreaPx() const override { return settings_.low_area_px; }
  double targetHighAreaPx() const override { return settings_.high_area_px; }
  std::optional<double> update(const ExposureMeasurement& measurement, const ExposureLimits& limits) override;
  void reset() override {}

 private:
  ReportExposureSettings settings_;
};

}  // namespace docksight::core
