#pragma once
// The factory half of every plugin, written once. A plugin's Qt object derives from one of
// these and adds only what moc must see in its own header:
//
//   class ThresholdDetectorPlugin final : public core::DetectorFactoryOf<ThresholdDetector> {
//     Q_OBJECT
//     Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_DETECTOR_IID FILE "metadata.json")
//     Q_INTERFACES(docksight::core::LedDetectorFactory)
//   };
//
// Each create call makes a new instance, owned by the host (one per camera). An instance class
// whose constructor takes the PluginContext gets it.
#include <memory>
#include <type_traits>

#include <QObject>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/interfaces/plugin_context.hpp"
#include "docksight/interfaces/pose_filter.hpp"
#include "docksight/interfaces/pose_output.hpp"
#include "docksight/interfaces/pose_solver.hpp"

namespace docksight::core {

template <typename Instance>
std::unique_ptr<Instance> makePluginInstance(const PluginContext& context) {
  if constexpr (std::is_constructible_v<Instance, const PluginContext&>) {
    return std::make_unique<Instance>(context);
  } else {
    (void)context;
    return std::make_unique<Instance>();
  }
}

template <typename Source>
class SourceFactoryOf : public QObject, public FrameSourceFactory {
 public:
  std::unique_ptr<FrameSource> createSource(const PluginContext& context) override {
    return makePluginInstance<Source>(context);
  }
};

template <typename Detector>
class DetectorFactoryOf : public QObject, public LedDetectorFactory {
 public:
  std::unique_ptr<LedDetector> createDetector(const PluginContext& context) override {
    return makePluginInstance<Detector>(context);
  }
};

template <typename Identifier>
class IdentifierFactoryOf : public QObject, public LedIdentifierFactory {
 public:
  std::unique_ptr<LedIdentifier> createIdentifier(const PluginContext& context) override {
    return makePluginInstance<Identifier>(context);
  }
};

template <typename Solver>
class SolverFactoryOf : public QObject, public PoseSolverFactory {
 public:
  std::unique_ptr<PoseSolver> createSolver(const PluginContext& context) override {
    return makePluginInstance<Solver>(context);
  }
};

template <typename Filter>
class FilterFactoryOf : public QObject, public PoseFilterFactory {
 public:
  std::unique_ptr<PoseFilter> createFilter(const PluginContext& context) override {
    return makePluginInstance<Filter>(context);
  }
};

template <typename Output>
class OutputFactoryOf : public QObject, public PoseOutputFactory {
 public:
  std::unique_ptr<PoseOutput> createOutput(const PluginContext& context) override {
    return makePluginInstance<Output>(context);
  }
};

}  // namespace docksight::core
