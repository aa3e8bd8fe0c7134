#pragma once
// The configuration a session runs with now: the one it was built from with every owner's
// values in force laid over it (PipelineRunner::valuesOf: live edits from the parameter panel
// included). What a recording saves as configuration.json and what "re-process with the current
// settings" re-runs a recording with.
#include <QJsonObject>

#include "docksight/config.hpp"
#include "docksight/ui/session/pipeline_session.hpp"

namespace docksight::ui {

core::Configuration configurationInForce(const PipelineSession& session);

// configuration.json of a recording is core::replayConfiguration (docksight/io/recording_description.hpp).

}  // namespace docksight::ui
