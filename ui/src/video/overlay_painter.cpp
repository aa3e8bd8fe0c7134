#include "overlay_painter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <QPainter>
#include <QPainterPath>

namespace docksight::ui {

namespace {

// Detectors without a colour hint, in turn.
const QColor kFallbackDetectorColours[] = {QColor(0, 200, 255), QColor(255, 140, 0), QColor(200, 120, 255)};
const QColor kRegion(80, 160, 255);
const QColor kTrack(255, 255, 255);
const QColor kModel(255, 0, 255);
const QColor kIdentity(255, 255, 255);
const QColor kTruth(255, 120, 0);

}  // namespace

void DetectorStyles::add(const std::string& detector_id, QColor colour) {
  if (!colour.isValid()) colour = kFallbackDetectorColours[fallbacks_used_++ % std::size(kFallbackDetectorColours)];
  styles_.emplace_back(detector_id, colour);
}

QColor DetectorStyles::colourOf(const std::string& detector_id) const {
  for (const auto& [id, colour] : styles_)
    if (id == detector_id) return colour;
  return unattributed();
}

std::size_t DetectorStyles::rankOf(const std::string& detector_id) const {
  for (std::size_t i = 0; i < styles_.size(); ++i)
    if (styles_[i].first == detector_id) return i;
  return styles_.size();
}

QColor DetectorStyles::unattributed() { return kFallbackDetectorColours[0]; }

OverlayPainter::OverlayPainter(QPainter& painter, const QTransform& image_to_widget, const DetectorStyles& styles)
    : painter_(painter), transform_(image_to_widget), styles_(styles) {
  scale_ = std::sqrt(std::abs(image_to_widget.determinant()));
  if (!(scale_ > 0.0) || !std::isfinite(scale_)) scale_ = 1.0;
}

QPointF OverlayPainter::toWidget(double x_px, double y_px) const {
  // Detection centroids are in pixel-centre coordinates (pixel i covers i - 0.5 .. i + 0.5).
  return transform_.map(QPointF(x_px + 0.5, y_px + 0.5));
}

double OverlayPainter::radiusFor(double area_px) const {
  const double blob_radius_px = std::sqrt(std::max(area_px, 0.0) / std::numbers::pi);
  return blob_radius_px * scale_ + 6.0;
}

void OverlayPainter::paint(const core::FrameResult& result, const core::CameraModel& camera,
                           const core::UuvModel& uuv, const OverlayLayers& layers) {
  painter_.save();
  painter_.setRenderHint(QPainter::Antialiasing, true);
  if (layers.regions) paintRegions(result);
  if (layers.truth) paintTruth(result);
  if (layers.model) {
    if (const auto pose = result.bestPose(); pose && pose->isFinite()) paintModel(*pose, camera, uuv, kModel);
  }
  if (layers.candidates) paintCandidates(result);
  if (layers.tracks) paintTracks(result);
  if (layers.detections) paintDetections(result);
  if (layers.identities) paintIdentities(result, uuv);
  painter_.restore();
}

void OverlayPainter::paintRegions(const core::FrameResult& result) {
  QPen pen(kRegion, 1.0, Qt::DashLine);
  pen.setCosmetic(true);
  painter_.setPen(pen);
  painter_.setBrush(Qt::NoBrush);
  for (const cv::Rect& roi : result.regions_of_interest) {
    const QPointF top_left = transform_.map(QPointF(roi.x, roi.y));
    const QPointF bottom_right = transform_.map(QPointF(roi.x + roi.width, roi.y + roi.height));
    painter_.drawRect(QRectF(top_left, bottom_right));
  }
}

void OverlayPainter::paintCandidates(const core::FrameResult& result) {
  for (const auto& candidate : result.candidates) {
    const QColor colour = candidate.detectors.empty() ? DetectorStyles::unattributed()
                                                      : styles_.colourOf(candidate.detectors.front());
    QPen pen(colour, 1.0, Qt::DotLine);
    pen.setCosmetic(true);
    painter_.setPen(pen);
    painter_.setBrush(Qt::NoBrush);
    const QPointF centre = toWidget(candidate.centroid_px.x, candidate.centroid_px.y);
    const double r = radiusFor(candidate.area_px) - 2.0;
    painter_.drawEllipse(centre, r, r);
  }
}

void OverlayPainter::paintDetections(const core::FrameResult& result) {
  painter_.setBrush(Qt::NoBrush);
  for (const auto& detection : result.detections) {
    const QPointF centre = toWidget(detection.centroid_px.x, detection.centroid_px.y);
    const double r = radiusFor(detection.area_px);
    // One ring per detector that found it, innermost for the first (best) detector, so a
    // fused detection of both detectors shows green inside yellow.
    double ring = r;
    if (detection.detectors.empty()) {
      QPen pen(DetectorStyles::unattributed(), 2.0);
      painter_.setPen(pen);
      painter_.drawEllipse(centre, ring, ring);
      continue;
    }
    std::vector<std::string> order = detection.detectors;
    std::stable_sort(order.begin(), order.end(), [this](const std::string& a, const std::string& b) {
      return styles_.rankOf(a) < styles_.rankOf(b);
    });
    for (const auto& id : order) {
      QPen pen(styles_.colourOf(id), 2.0);
      painter_.setPen(pen);
      painter_.drawEllipse(centre, ring, ring);
      ring += 3.0;
    }
  }
}

void OverlayPainter::paintTracks(const core::FrameResult& result) {
  QFont font = painter_.font();
  font.setPointSizeF(8.0);
  painter_.setFont(font);
  for (const auto& track : result.tracks) {
    const QPointF centre = toWidget(track.position_px.x, track.position_px.y);
    QPen pen(track.confirmed ? kTrack : QColor(160, 160, 160), 1.0);
    pen.setCosmetic(true);
    painter_.setPen(pen);
    painter_.setBrush(Qt::NoBrush);
    const double half = radiusFor(track.last_detection.area_px) + 6.0;
    painter_.drawRect(QRectF(centre.x() - half, centre.y() - half, 2 * half, 2 * half));
    // Velocity over the next 0.5 s.
    const QPointF ahead = toWidget(track.position_px.x + 0.5 * track.velocity_px_s.x,
                                   track.position_px.y + 0.5 * track.velocity_px_s.y);
    painter_.drawLine(centre, ahead);
    painter_.drawText(QPointF(centre.x() - half, centre.y() - half - 2.0), QStringLiteral("T%1").arg(track.id));
  }
}

void OverlayPainter::paintIdentities(const core::FrameResult& result, const core::UuvModel& uuv) {
  QFont font = painter_.font();
  font.setPointSizeF(10.0);
  font.setBold(true);
  painter_.setFont(font);
  for (const auto& identity : result.identities) {
    if (identity.detection_index >= result.detections.size()) continue;
    const auto& detection = result.detections[identity.detection_index];
    const QString name = identity.led_index < uuv.leds.size()
                             ? QString::fromStdString(uuv.leds[identity.led_index].id)
                             : QStringLiteral("LED %1").arg(identity.led_index);
    const QPointF centre = toWidget(detection.centroid_px.x, detection.centroid_px.y);
    const double r = radiusFor(detection.area_px) + 8.0;
    const QPointF anchor(centre.x() + r * 0.7, centre.y() - r * 0.7);
    // A dark halo keeps the label readable over a bright blob.
    QPainterPath path;
    path.addText(anchor, font, name);
    painter_.setPen(QPen(QColor(0, 0, 0, 200), 3.0));
    painter_.setBrush(Qt::NoBrush);
    painter_.drawPath(path);
    painter_.setPen(Qt::NoPen);
    painter_.setBrush(kIdentity);
    painter_.drawPath(path);
  }
}

void OverlayPainter::paintModel(const core::Pose& pose, const core::CameraModel& camera, const core::UuvModel& uuv,
                                const QColor& colour) {
  QPen pen(colour, 1.0);
  pen.setCosmetic(true);
  painter_.setPen(pen);
  painter_.setBrush(Qt::NoBrush);
  const auto project = [&](const Eigen::Vector3d& body_m) -> std::optional<QPointF> {
    const auto pixel = camera.project(pose.toCamera(body_m));
    if (!pixel) return std::nullopt;
    return transform_.map(QPointF(pixel->x() + 0.5, pixel->y() + 0.5));
  };
  // The hull: its two end rings and four lines along it.
  const double half_length = uuv.hull.length_m / 2.0;
  const double radius = uuv.hull.radius_m;
  constexpr int kSegments = 24;
  for (const double x : {-half_length, half_length}) {
    std::optional<QPointF> previous;
    for (int i = 0; i <= kSegments; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / kSegments;
      const auto point = project({x, radius * std::cos(angle), radius * std::sin(angle)});
      if (point && previous) painter_.drawLine(*previous, *point);
      previous = point;
    }
  }
  for (int i = 0; i < 4; ++i) {
    const double angle = std::numbers::pi / 2.0 * i;
    const auto a = project({-half_length, radius * std::cos(angle), radius * std::sin(angle)});
    const auto b = project({half_length, radius * std::cos(angle), radius * std::sin(angle)});
    if (a && b) painter_.drawLine(*a, *b);
  }
  // The LEDs where the pose puts them.
  for (const auto& led : uuv.leds) {
    const auto point = project(led.position_m);
    if (!point) continue;
    painter_.drawLine(QPointF(point->x() - 5, point->y()), QPointF(point->x() + 5, point->y()));
    painter_.drawLine(QPointF(point->x(), point->y() - 5), QPointF(point->x(), point->y() + 5));
  }
}

void OverlayPainter::paintTruth(const core::FrameResult& result) {
  if (!result.frame || !result.frame->truth) return;
  QPen pen(kTruth, 1.0);
  pen.setCosmetic(true);
  painter_.setPen(pen);
  for (const auto& led : result.frame->truth->leds) {
    if (!led.visible) continue;
    const QPointF point = transform_.map(QPointF(led.pixel.x() + 0.5, led.pixel.y() + 0.5));
    painter_.drawLine(QPointF(point.x() - 4, point.y() - 4), QPointF(point.x() + 4, point.y() + 4));
    painter_.drawLine(QPointF(point.x() - 4, point.y() + 4), QPointF(point.x() + 4, point.y() - 4));
  }
}

}  // namespace docksight::ui
