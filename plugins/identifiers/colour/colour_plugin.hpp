#pragma once
// The Qt plugin object: a factory of colour identifiers, one per camera.
#include "colour_identifier.hpp"
#include "docksight/interfaces/plugin_factory.hpp"

namespace docksight::plugins::colour {

class ColourIdentifierPlugin final : public core::IdentifierFactoryOf<ColourIdentifier> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_IDENTIFIER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::LedIdentifierFactory)
};

}  // namespace docksight::plugins::colour
