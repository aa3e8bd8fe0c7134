#include "docksight/ui/scene/scene_panel.hpp"

#include <QLabel>
#include <QToolBar>
#include <QVBoxLayout>

namespace docksight::ui {

ScenePanel::ScenePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("scenePanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  auto* tool_bar = new QToolBar(this);
  view_ = new SceneView(this);
  const auto addPreset = [&](const QString& text, const QString& tip, ScenePreset preset) {
    tool_bar->addAction(text, this, [this, preset] { view_->setPreset(preset); })->setToolTip(tip);
  };
  addPreset(tr("Oblique"), tr("Camera and UUV from above and behind"), ScenePreset::Oblique);
  addPreset(tr("Camera"), tr("The docking camera's own view"), ScenePreset::FromCamera);
  addPreset(tr("Side"), tr("From the side (range and depth)"), ScenePreset::Side);
  addPreset(tr("Top"), tr("From above (range and bearing)"), ScenePreset::Top);
  addPreset(tr("Fit"), tr("Everything in view"), ScenePreset::Fit);
  tool_bar->addSeparator();
  tool_bar->addAction(tr("Clear trails"), view_, &SceneView::clearTrails);
  legend_ = new QLabel(
      tr("<span style='color:#ff8c0d'>&#9632;</span> estimate &nbsp; "
         "<span style='color:#4ce6ff'>&#9632;</span> truth &nbsp; "
         "<span style='color:#ffd933'>&#9632;</span> trail &nbsp; "
         "<span style='color:#ff4040'>&#9632;</span> 2&sigma; position &nbsp; "
         "drag: orbit, right-drag: pan, wheel: zoom"),
      this);
  legend_->setObjectName(QStringLiteral("sceneLegend"));
  layout->addWidget(tool_bar);
  layout->addWidget(view_, 1);
  layout->addWidget(legend_);
}

void ScenePanel::setModels(const core::CameraModel& camera, const core::UuvModel& uuv) {
  view_->setModels(camera, uuv);
}

void ScenePanel::showResult(const core::FrameResult& result) { view_->showResult(result); }

}  // namespace docksight::ui
