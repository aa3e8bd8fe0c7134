#include "docksight/ui/session/session_configuration.hpp"

#include "docksight/parameters.hpp"

namespace docksight::ui {

core::Configuration configurationInForce(const PipelineSession& session) {
  core::Configuration configuration = session.configuration();
  const core::PipelineRunner& runner = session.runner();
  for (const auto& owner : runner.parameterOwners()) {
    const core::ParameterSet values = runner.valuesOf(owner);
    if (values.empty()) continue;
    // Every value in force, written as a user layer: what the session was built from and what
    // the operator changed since.
    QJsonObject& layer = configuration.parameters[owner];
    const QJsonObject json = core::parametersToJson(values);
    for (auto it = json.begin(); it != json.end(); ++it) layer.insert(it.key(), it.value());
  }
  return configuration;
}

}  // namespace docksight::ui
