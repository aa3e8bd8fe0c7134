// Pipeline::create: every component a configuration names, built through the plugin registry,
// and the camera and UUV models the run uses.
#include "docksight/io/model_files.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/plugin_registry.hpp"

namespace docksight::core {

namespace {

template <typename Interface, typename Create>
Result<PluginSlot<Interface>> slotFor(const PluginRegistry& registry, PluginKind kind, const std::string& id,
                                      Create create) {
  auto instance = create(id);
  if (!instance) return instance.status();
  const PluginInfo* info = registry.find(kind, id);
  return PluginSlot<Interface>{id, std::move(instance).value(), info ? info->schema : ParameterSchema{}};
}

// The configuration's model, else the source's, else the configuration's default.
Result<UuvModel> uuvModelFor(const Configuration& configuration, const FrameSource& source) {
  if (!configuration.uuv_path.empty()) return loadUuvModel(configuration.uuv_path);
  if (auto known = source.uuvModel()) return *known;
  if (configuration.default_uuv_path.empty())
    return Status::error("the source knows no UUV model and the configuration names none");
  auto fallback = loadUuvModel(configuration.default_uuv_path);
  if (!fallback) return Status::error("the source knows no UUV model; the default model: " + fallback.error());
  return fallback;
}

}  // namespace

Result<std::unique_ptr<Pipeline>> Pipeline::create(PluginRegistry& registry, const Configuration& configuration) {
  if (auto s = validateAgainst(configuration, registry); !s) return s;
  PipelineComponents components;

  auto source = slotFor<FrameSource>(registry, PluginKind::Source, configuration.source,
                                     [&registry](const std::string& id) { return registry.createSource(id); });
  if (!source) return source.status();
  components.source = std::move(source).value();
  // The source is configured before the models are read: a sequence or a simulator knows its
  // camera only once it has its parameters.
  {
    auto values = ownerValues(configuration, components.source.id, components.source.schema);
    if (!values) return values.status();
    if (auto s = components.source.instance->configure(values.value()); !s)
      return Status::error("source '" + configuration.source + "': " + s.message());
  }

  for (const auto& id : configuration.detectors) {
    auto detector = slotFor<LedDetector>(registry, PluginKind::Detector, id,
                                         [&registry](const std::string& i) { return registry.createDetector(i); });
    if (!detector) return detector.status();
    components.detectors.push_back(std::move(detector).value());
  }
  if (!configuration.identifier.empty()) {
    auto identifier = slotFor<LedIdentifier>(registry, PluginKind::Identifier, configuration.identifier,
                                             [&registry](const std::string& i) { return registry.createIdentifier(i); });
    if (!identifier) return identifier.status();
    components.identifier = std::move(identifier).value();
  }
  auto solver = slotFor<PoseSolver>(registry, PluginKind::Solver, configuration.solver,
                                    [&registry](const std::string& i) { return registry.createSolver(i); });
  if (!solver) return solver.status();
  components.solver = std::move(solver).value();
  if (configuration.hasFilter()) {
    auto filter = slotFor<PoseFilter>(registry, PluginKind::Filter, configuration.filter,
                                      [&registry](const std::string& i) { return registry.createFilter(i); });
    if (!filter) return filter.status();
    components.filter = std::move(filter).value();
  }
  for (const auto& id : configuration.outputs) {
    auto output = slotFor<PoseOutput>(registry, PluginKind::Output, id,
                                      [&registry](const std::string& i) { return registry.createOutput(i); });
    if (!output) return output.status();
    components.outputs.push_back(std::move(output).value());
  }

  if (!configuration.camera_path.empty()) {
    auto camera = loadCameraModel(configuration.camera_path);
    if (!camera) return camera.status();
    components.camera = camera.value();
  } else {
    // A camera knows its sensor (size, pixel format) only once it is open: a live source is
    // opened here, so that every stage is built for the frames it will deliver. start() then
    // finds it open.
    const PluginInfo* info = registry.find(PluginKind::Source, components.source.id);
    if (info && info->hints.live)
      if (auto s = components.source.instance->open(); !s)
        return Status::error("source '" + configuration.source + "': " + s.message());
    components.camera = components.source.instance->cameraModel();
  }
  auto uuv = uuvModelFor(configuration, *components.source.instance);
  if (!uuv) return uuv.status();
  components.uuv = std::move(uuv).value();
  return fromComponents(std::move(components), configuration);
}

}  // namespace docksight::core
