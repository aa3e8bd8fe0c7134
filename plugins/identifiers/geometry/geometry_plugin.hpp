#pragma once
// The Qt plugin object: a factory of geometry identifiers, one per camera.
#include "docksight/interfaces/plugin_factory.hpp"
#include "geometry_identifier.hpp"

namespace docksight::plugins::geometry {

class GeometryIdentifierPlugin final : public core::IdentifierFactoryOf<GeometryIdentifier> {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID DOCKSIGHT_LED_IDENTIFIER_IID FILE "metadata.json")
  Q_INTERFACES(docksight::core::LedIdentifierFactory)
};

}  // namespace docksight::plugins::geometry
