#include "docksight/ui/shell/console_settings.hpp"

#include <QJsonDocument>
#include <QSettings>

namespace docksight::ui {

namespace {

const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");
const QString kScenePreset = QStringLiteral("view/scene_preset");
const QString kVideoFitting = QStringLiteral("view/video_fitting");
const QString kVideoZoom = QStringLiteral("view/video_zoom");
const QString kLastSource = QStringLiteral("session/last_source");
const QString kLastSourceParameters = QStringLiteral("session/last_source_parameters");
const QString kLastConfiguration = QStringLiteral("session/last_configuration");

}  // namespace

ConsoleSettings::ConsoleSettings(std::unique_ptr<QSettings> settings) : settings_(std::move(settings)) {}
ConsoleSettings::~ConsoleSettings() = default;

std::shared_ptr<ConsoleSettings> ConsoleSettings::openDefault() {
  return std::shared_ptr<ConsoleSettings>(
      new ConsoleSettings(std::make_unique<QSettings>(QStringLiteral("DockSight"), QStringLiteral("docksight"))));
}

std::shared_ptr<ConsoleSettings> ConsoleSettings::openFile(const std::string& path) {
  return std::shared_ptr<ConsoleSettings>(
      new ConsoleSettings(std::make_unique<QSettings>(QString::fromStdString(path), QSettings::IniFormat)));
}

void ConsoleSettings::reset() {
  settings_->clear();
  settings_->sync();
}

void ConsoleSettings::sync() { settings_->sync(); }

std::string ConsoleSettings::fileName() const { return settings_->fileName().toStdString(); }

QByteArray ConsoleSettings::windowGeometry() const { return settings_->value(kGeometry).toByteArray(); }
QByteArray ConsoleSettings::windowState() const { return settings_->value(kState).toByteArray(); }

void ConsoleSettings::setWindowLayout(const QByteArray& geometry, const QByteArray& state) {
  settings_->setValue(kGeometry, geometry);
  settings_->setValue(kState, state);
}

ViewPresets ConsoleSettings::viewPresets() const {
  ViewPresets presets;
  bool ok = false;
  const int preset = settings_->value(kScenePreset).toInt(&ok);
  if (ok) presets.scene_preset = preset;
  presets.video_fitting = settings_->value(kVideoFitting, true).toBool();
  const double zoom = settings_->value(kVideoZoom, 1.0).toDouble(&ok);
  presets.video_zoom = ok && zoom > 0.0 ? zoom : 1.0;
  return presets;
}

void ConsoleSettings::setViewPresets(const ViewPresets& presets) {
  if (presets.scene_preset) settings_->setValue(kScenePreset, *presets.scene_preset);
  else settings_->remove(kScenePreset);
  settings_->setValue(kVideoFitting, presets.video_fitting);
  settings_->setValue(kVideoZoom, presets.video_zoom);
}

RememberedSession ConsoleSettings::rememberedSession() const {
  RememberedSession remembered;
  const QString configuration = settings_->value(kLastConfiguration).toString();
  if (!configuration.isEmpty()) remembered.configuration_path = configuration.toStdString();
  const QString source = settings_->value(kLastSource).toString();
  if (!source.isEmpty()) {
    remembered.source = source.toStdString();
    remembered.source_parameters =
        QJsonDocument::fromJson(settings_->value(kLastSourceParameters).toString().toUtf8()).object();
  }
  return remembered;
}

void ConsoleSettings::setLastSource(const std::string& source, const QJsonObject& parameters) {
  settings_->setValue(kLastSource, QString::fromStdString(source));
  settings_->setValue(kLastSourceParameters,
                      QString::fromUtf8(QJsonDocument(parameters).toJson(QJsonDocument::Compact)));
}

void ConsoleSettings::setLastConfigurationPath(const std::string& path) {
  settings_->setValue(kLastConfiguration, QString::fromStdString(path));
}

}  // namespace docksight::ui
