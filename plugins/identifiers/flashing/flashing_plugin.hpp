#pragma once
// The Qt plugin object: a factory of flashing identifiers, one per camera.
#include "docksight/interfaces/plugin_factory.hpp"
#include "flashing_identifier.hpp"

namespace docksight::plugins::flashing {

class FlashingIdentifierPlugin final : public core::IdentifierFactoryOf<FlashingIdentifier> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_IDENTIFIER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::LedIdentifierFactory)
};

}  // namespace docksight::plugins::flashing
