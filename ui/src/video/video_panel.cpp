#include "docksight/ui/video/video_panel.hpp"

#include <cmath>

#include <QActionGroup>
#include <QLabel>
#include <QMenu>
#include <QSpinBox>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>

#include "docksight/camera_model.hpp"

namespace docksight::ui {

VideoPanel::VideoPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("videoPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  tool_bar_ = new QToolBar(this);
  tool_bar_->setIconSize(QSize(16, 16));
  view_ = new VideoView(this);
  layout->addWidget(tool_bar_);
  layout->addWidget(view_, 1);
  auto* status = new QWidget(this);
  auto* status_layout = new QHBoxLayout(status);
  status_layout->setContentsMargins(4, 0, 4, 0);
  info_ = new QLabel(status);
  info_->setObjectName(QStringLiteral("videoInfo"));
  cursor_ = new QLabel(status);
  cursor_->setObjectName(QStringLiteral("videoCursor"));
  status_layout->addWidget(info_, 1);
  status_layout->addWidget(cursor_);
  layout->addWidget(status);
  buildToolBar();
  connect(view_, &VideoView::hovered, this, &VideoPanel::onHovered);
  connect(view_, &VideoView::zoomChanged, this, [this](double) { updateInfo(); });
}

void VideoPanel::buildToolBar() {
  tool_bar_->addAction(tr("Fit"), view_, &VideoView::fitToWindow)->setToolTip(tr("Fit the frame to the view (F)"));
  tool_bar_->addAction(tr("1:1"), this, [this] { view_->setZoom(1.0, QPointF(view_->width() / 2.0, view_->height() / 2.0)); })
      ->setToolTip(tr("One image pixel per screen pixel (1)"));
  tool_bar_->addSeparator();

  tool_bar_->addWidget(new QLabel(tr(" Levels "), tool_bar_));
  black_ = new QSpinBox(tool_bar_);
  black_->setObjectName(QStringLiteral("blackLevel"));
  black_->setToolTip(tr("Raw pixel value shown as black"));
  white_ = new QSpinBox(tool_bar_);
  white_->setObjectName(QStringLiteral("whiteLevel"));
  white_->setToolTip(tr("Raw pixel value shown as white"));
  for (QSpinBox* box : {black_, white_}) {
    box->setRange(0, 65535);
    box->setKeyboardTracking(false);
    tool_bar_->addWidget(box);
    connect(box, &QSpinBox::valueChanged, this, &VideoPanel::onLevelsEdited);
  }
  white_->setValue(255);
  tool_bar_->addAction(tr("Stretch"), this, &VideoPanel::stretchLevels)
      ->setToolTip(tr("Levels from this frame's histogram (dark 1 %, bright 0.01 %)"));
  tool_bar_->addAction(tr("Full"), this, &VideoPanel::fullRangeLevels)->setToolTip(tr("Levels 0 to full scale"));
  tool_bar_->addSeparator();

  auto* tools = new QActionGroup(this);
  const auto addTool = [&](const QString& text, const QString& tip, VideoTool tool) {
    QAction* action = tool_bar_->addAction(text);
    action->setCheckable(true);
    action->setToolTip(tip);
    action->setObjectName(QStringLiteral("tool") + text.simplified().remove(QLatin1Char(' ')));
    tools->addAction(action);
    connect(action, &QAction::triggered, this, [this, tool] { view_->setTool(tool); });
    return action;
  };
  addTool(tr("Pan"), tr("Drag to pan, wheel to zoom (Esc)"), VideoTool::Navigate)->setChecked(true);
  addTool(tr("Mask"), tr("Draw regions the detectors ignore"), VideoTool::DrawMask);
  addTool(tr("Erase"), tr("Erase ignored regions"), VideoTool::EraseMask);
  brush_ = new QSpinBox(tool_bar_);
  brush_->setObjectName(QStringLiteral("brushRadius"));
  brush_->setRange(1, 500);
  brush_->setValue(static_cast<int>(view_->brushRadius()));
  brush_->setSuffix(tr(" px"));
  brush_->setToolTip(tr("Brush radius in image pixels"));
  tool_bar_->addWidget(brush_);
  connect(brush_, &QSpinBox::valueChanged, this, [this](int radius) { view_->setBrushRadius(radius); });
  tool_bar_->addAction(tr("Clear mask"), view_, &VideoView::clearIgnoreMask);
  tool_bar_->addSeparator();

  auto* layers_button = new QToolButton(tool_bar_);
  layers_button->setText(tr("Layers"));
  layers_button->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(layers_button);
  const auto addLayer = [&](const QString& text, bool OverlayLayers::*member) {
    QAction* action = menu->addAction(text);
    action->setCheckable(true);
    action->setChecked(view_->layers().*member);
    connect(action, &QAction::toggled, this, [this, member](bool on) {
      OverlayLayers layers = view_->layers();
      layers.*member = on;
      view_->setLayers(layers);
    });
  };
  addLayer(tr("Detections (threshold green, gradient yellow)"), &OverlayLayers::detections);
  addLayer(tr("Raw candidates of every detector"), &OverlayLayers::candidates);
  addLayer(tr("Identified LED ids"), &OverlayLayers::identities);
  addLayer(tr("Regions of interest"), &OverlayLayers::regions);
  addLayer(tr("Tracks"), &OverlayLayers::tracks);
  addLayer(tr("UUV model at the pose"), &OverlayLayers::model);
  addLayer(tr("True LED positions (simulator)"), &OverlayLayers::truth);
  layers_button->setMenu(menu);
  tool_bar_->addWidget(layers_button);
}

void VideoPanel::setModels(const core::CameraModel& camera, const core::UuvModel& uuv) {
  view_->setModels(camera, uuv);
}

void VideoPanel::showResult(std::shared_ptr<const core::FrameResult> result) {
  if (result && result->frame) {
    const double full_scale = result->frame->fullScale();
    if (full_scale != full_scale_) {
      full_scale_ = full_scale;
      black_->setMaximum(static_cast<int>(full_scale));
      white_->setMaximum(static_cast<int>(full_scale));
      if (!user_levels_) {
        const QSignalBlocker block_black(black_);
        const QSignalBlocker block_white(white_);
        black_->setValue(0);
        white_->setValue(static_cast<int>(full_scale));
        view_->setLevels({0.0, full_scale});
      }
    }
  }
  view_->showResult(std::move(result));
  updateInfo();
}

void VideoPanel::onLevelsEdited() {
  user_levels_ = true;
  double black = black_->value();
  double white = white_->value();
  if (white <= black) white = black + 1.0;
  view_->setLevels({black, white});
}

void VideoPanel::stretchLevels() {
  const auto result = view_->result();
  if (!result || !result->frame) return;
  const DisplayLevels levels = stretchedLevels(result->frame->image, 0.01, 0.9999);
  const QSignalBlocker block_black(black_);
  const QSignalBlocker block_white(white_);
  black_->setValue(static_cast<int>(levels.black));
  white_->setValue(static_cast<int>(std::ceil(levels.white)));
  user_levels_ = true;
  view_->setLevels(levels);
}

void VideoPanel::fullRangeLevels() {
  const double full_scale = full_scale_ > 0.0 ? full_scale_ : 255.0;
  const QSignalBlocker block_black(black_);
  const QSignalBlocker block_white(white_);
  black_->setValue(0);
  white_->setValue(static_cast<int>(full_scale));
  user_levels_ = false;
  view_->setLevels({0.0, full_scale});
}

void VideoPanel::onHovered(QPointF image_px, double value) {
  if (std::isnan(value)) {
    cursor_->clear();
    return;
  }
  cursor_->setText(tr("(%1, %2) = %3")
                       .arg(static_cast<int>(std::floor(image_px.x())))
                       .arg(static_cast<int>(std::floor(image_px.y())))
                       .arg(value, 0, 'f', 0));
}

void VideoPanel::updateInfo() {
  const auto result = view_->result();
  if (!result || !result->frame) {
    info_->setText(tr("no frame"));
    return;
  }
  const auto& frame = *result->frame;
  const char* format = frame.image.type() == CV_8UC3 ? "BGR" : "mono";
  info_->setText(tr("frame %1   %2 x %3 %4 %5-bit   zoom %6 %   %7 detections")
                     .arg(static_cast<qulonglong>(frame.sequence))
                     .arg(frame.image.cols)
                     .arg(frame.image.rows)
                     .arg(QLatin1String(format))
                     .arg(frame.significant_bits)
                     .arg(view_->zoom() * 100.0, 0, 'f', 0)
                     .arg(result->detections.size()));
}

}  // namespace docksight::ui
