#pragma once
// The Qt plugin object: a factory of ground-truth identifiers.
#include "docksight/interfaces/plugin_factory.hpp"
#include "truth_identifier.hpp"

namespace docksight::plugins::truth {

class TruthIdentifierPlugin final : public core::IdentifierFactoryOf<TruthIdentifier> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_IDENTIFIER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::LedIdentifierFactory)
};

}  // namespace docksight::plugins::truth
