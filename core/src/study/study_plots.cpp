#include "docksight/study/study_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include <QJsonDocument>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "docksight/io/json_file.hpp"

namespace docksight::core {

namespace {

constexpr int kWidth = 960;
constexpr int kPanelHeight = 320;
constexpr int kTitleHeight = 70;
constexpr int kLeft = 80, kRight = 30, kTop = 20, kBottom = 40;
const cv::Scalar kInk(30, 30, 30);
const cv::Scalar kGrid(220, 220, 220);

cv::Scalar colourOf(int led_count) {
  switch (led_count) {
    case 3: return {200, 90, 20};   // blue
    case 4: return {40, 160, 40};   // green
    default: return {30, 30, 210};  // red
  }
}

std::string shortText(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

struct Panel {
  cv::Rect area;  // the plotting area inside the image
  double x_max = 1.0;
  double y_min = 0.0;
  double y_max = 1.0;
  cv::Point at(double x, double y) const {
    const double fx = x / x_max;
    const double fy = (y - y_min) / (y_max - y_min);
    return {area.x + static_cast<int>(std::lround(fx * area.width)),
            area.y + area.height - static_cast<int>(std::lround(fy * area.height))};
  }
};

void drawAxes(cv::Mat& image, const Panel& panel, double bin_m, const std::string& y_label) {
  const int steps = 5;
  for (int i = 0; i <= steps; ++i) {
    const double y = panel.y_min + (panel.y_max - panel.y_min) * i / steps;
    const cv::Point p = panel.at(0.0, y);
    cv::line(image, p, {panel.area.x + panel.area.width, p.y}, kGrid, 1);
    cv::putText(image, shortText(y), {8, p.y + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
  }
  for (double x = 0.0; x <= panel.x_max + 1e-9; x += bin_m) {
    const cv::Point p = panel.at(x, panel.y_min);
    cv::line(image, p, {p.x, panel.area.y}, kGrid, 1);
    cv::putText(image, shortText(x), {p.x - 8, p.y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
  }
  cv::rectangle(image, panel.area, kInk, 1);
  if (panel.y_min < 0.0 && panel.y_max > 0.0)
    cv::line(image, panel.at(0.0, 0.0), panel.at(panel.x_max, 0.0), kInk, 1);
  cv::putText(image, y_label, {panel.area.x + 8, panel.area.y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, kInk, 1, cv::LINE_AA);
  cv::putText(image, "true range (m)", {panel.area.x + panel.area.width - 120, panel.area.y + panel.area.height + 34},
              cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
}

cv::Mat plotCondition(const ErrorModel& model, std::size_t condition) {
  std::vector<const ErrorModelCell*> cells;
  for (const ErrorModelCell& cell : model.cells)
    if (cell.condition == condition) cells.push_back(&cell);
  double x_max = model.range_bin_m, std_max = 0.0, bias_abs = 0.0;
  for (const ErrorModelCell* cell : cells) {
    const QuantityEstimate& e = cell->quantities[0];
    x_max = std::max(x_max, cell->range_bin_high_m);
    std_max = std::max(std_max, e.std_ci ? e.std_ci->second : e.std_dev);
    bias_abs = std::max(bias_abs, e.bias_ci ? std::max(std::abs(e.bias_ci->first), std::abs(e.bias_ci->second))
                                            : std::abs(e.bias));
  }
  cv::Mat image(kTitleHeight + 2 * kPanelHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  // Title: the plan and the condition's settings, in two lines if long.
  std::string settings = QJsonDocument(model.conditions[condition].settings).toJson(QJsonDocument::Compact).toStdString();
  std::string second;
  if (settings.size() > 95) {
    const auto cut = settings.rfind(',', 95);
    second = settings.substr(cut == std::string::npos ? 95 : cut + 1);
    settings = settings.substr(0, cut == std::string::npos ? 95 : cut + 1);
  }
  cv::putText(image, model.plan + ": range error against range, condition " + std::to_string(condition), {10, 22},
              cv::FONT_HERSHEY_SIMPLEX, 0.6, kInk, 1, cv::LINE_AA);
  cv::putText(image, settings, {10, 44}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
  if (!second.empty()) cv::putText(image, second, {10, 62}, cv::FONT_HERSHEY_SIMPLEX, 0.42, kInk, 1, cv::LINE_AA);
  Panel std_panel{{kLeft, kTitleHeight + kTop, kWidth - kLeft - kRight, kPanelHeight - kTop - kBottom},
                  x_max, 0.0, std_max > 0.0 ? 1.1 * std_max : 1.0};
  Panel bias_panel{{kLeft, kTitleHeight + kPanelHeight + kTop, kWidth - kLeft - kRight, kPanelHeight - kTop - kBottom},
                   x_max, bias_abs > 0.0 ? -1.1 * bias_abs : -1.0, bias_abs > 0.0 ? 1.1 * bias_abs : 1.0};
  drawAxes(image, std_panel, model.range_bin_m, "std of range error (% of range), 95 % interval");
  drawAxes(image, bias_panel, model.range_bin_m, "bias of range error (% of range), 95 % interval");
  int legend_x = kWidth - 330;
  for (int led_count : {3, 4, 5}) {
    const cv::Scalar colour = colourOf(led_count);
    std::optional<cv::Point> last_std, last_bias;
    for (const ErrorModelCell* cell : cells) {
      if (cell->led_count != led_count) continue;
      const QuantityEstimate& e = cell->quantities[0];
      const double x = 0.5 * (cell->range_bin_low_m + cell->range_bin_high_m);
      const cv::Point s = std_panel.at(x, e.std_dev), b = bias_panel.at(x, e.bias);
      if (last_std) cv::line(image, *last_std, s, colour, 2, cv::LINE_AA);
      if (last_bias) cv::line(image, *last_bias, b, colour, 2, cv::LINE_AA);
      cv::circle(image, s, 4, colour, cv::FILLED, cv::LINE_AA);
      cv::circle(image, b, 4, colour, cv::FILLED, cv::LINE_AA);
      if (e.std_ci) cv::line(image, std_panel.at(x, e.std_ci->first), std_panel.at(x, e.std_ci->second), colour, 1);
      if (e.bias_ci) cv::line(image, bias_panel.at(x, e.bias_ci->first), bias_panel.at(x, e.bias_ci->second), colour, 1);
      last_std = s;
      last_bias = b;
    }
    const std::string label = led_count == 5 ? "5+ LEDs" : std::to_string(led_count) + " LEDs";
    cv::line(image, {legend_x, kTitleHeight + 34}, {legend_x + 24, kTitleHeight + 34}, colour, 2, cv::LINE_AA);
    cv::putText(image, label, {legend_x + 30, kTitleHeight + 39}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kInk, 1, cv::LINE_AA);
    legend_x += 100;
  }
  return image;
}

}  // namespace

Result<std::size_t> writeErrorModelPlots(const ErrorModel& model, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return Status::error(directory + ": cannot create the plot directory: " + error.message());
  for (std::size_t c = 0; c < model.conditions.size(); ++c) {
    std::vector<uchar> png;
    if (!cv::imencode(".png", plotCondition(model, c), png))
      return Status::error(directory + ": the plot of condition " + std::to_string(c) + " cannot be encoded");
    char name[64];
    std::snprintf(name, sizeof name, "/condition-%02zu.png", c);
    if (auto s = writeFileAtomically(directory + name, std::string(png.begin(), png.end())); !s) return s;
  }
  return model.conditions.size();
}

}  // namespace docksight::core
