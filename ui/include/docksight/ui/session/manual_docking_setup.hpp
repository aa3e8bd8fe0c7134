#pragma once
// Which source and scenario a manual docking run uses: resources/config/manual_docking.json, a
// configuration layer laid over the running configuration by "Start manual run". The console
// names no plugin itself; it learns the source (whose parameters the pilot's rates are) and
// the scenario value from that file.
#include <string>

#include "docksight/config.hpp"
#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

namespace docksight::ui {

struct ManualDockingSetup final {
  std::string path;      // the layer file
  std::string source;    // the source plugin flown (its id, the owner of the pilot parameters)
  std::string scenario;  // its "scenario" value that means a manual run

  // `configuration` with the layer laid over it.
  core::Result<core::Configuration> applyTo(const core::Configuration& configuration) const;
  // A session of `configuration` whose source has `source_values` is a manual run.
  bool isManualRun(const core::Configuration& configuration, const core::ParameterSet& source_values) const;
};

// Reads resources/config/manual_docking.json of the resource directory in use.
core::Result<ManualDockingSetup> loadManualDockingSetup();

}  // namespace docksight::ui
