#include "docksight/ui/session/manual_docking_setup.hpp"

#include "docksight/io/json_file.hpp"
#include "docksight/plugin_registry.hpp"

namespace docksight::ui {

namespace {
constexpr const char* kScenarioParameter = "scenario";
}

core::Result<ManualDockingSetup> loadManualDockingSetup() {
  ManualDockingSetup setup;
  setup.path = core::defaultResourceDirectory() + "/config/manual_docking.json";
  // The layer must load as a configuration; which source and scenario it names are read from
  // the file as written.
  if (auto layer = core::loadConfiguration(setup.path, {}, core::ConfigurationLayer::Defaults); !layer)
    return layer.status();
  auto json = core::readJsonObject(setup.path);
  if (!json) return json.status();
  setup.source = json->value(QLatin1String("source")).toString().toStdString();
  const QJsonValue scenario = json->value(QLatin1String("parameters"))
                                  .toObject()
                                  .value(QString::fromStdString(setup.source))
                                  .toObject()
                                  .value(QLatin1String(kScenarioParameter));
  if (setup.source.empty() || !scenario.isString())
    return core::Status::error(setup.path + ": needs a source and that source's '" + kScenarioParameter + "'");
  setup.scenario = scenario.toString().toStdString();
  return setup;
}

core::Result<core::Configuration> ManualDockingSetup::applyTo(const core::Configuration& configuration) const {
  return core::loadConfiguration(path, configuration, core::ConfigurationLayer::Defaults);
}

bool ManualDockingSetup::isManualRun(const core::Configuration& configuration,
                                     const core::ParameterSet& source_values) const {
  return !source.empty() && configuration.source == source &&
         source_values.getString(kScenarioParameter, "") == scenario;
}

}  // namespace docksight::ui
