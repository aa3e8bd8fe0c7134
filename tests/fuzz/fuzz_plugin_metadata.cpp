// A plugin's metadata.json, as the registry reads it from every plugin it loads: the parameter
// schema, then a parameters object checked against it. An accepted schema's own defaults must
// pass it, since the binder and the console start every plugin from them.
#include <string>

#include <QJsonDocument>
#include <QJsonObject>

#include "docksight/parameters.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string metadata(fuzz::text(data, size));
  auto schema = core::schemaFromMetadataJson(metadata);
  if (!schema) return 0;
  auto defaults = core::validate(schema.value(), core::defaults(schema.value()));
  fuzz::require(defaults.isOk(), "an accepted schema's defaults pass it");
  // The document's "values" object, if any, as a configuration would give values for this
  // plugin: accepted or refused, never a crash.
  const QJsonDocument document = QJsonDocument::fromJson(fuzz::bytes(data, size));
  if (document.isObject()) {
    const QJsonValue values = document.object().value(QLatin1String("values"));
    if (values.isObject()) {
      auto parsed = core::parametersFromJson(schema.value(), values.toObject(), "metadata.json values");
      if (parsed) {
        auto written = core::parametersFromJson(schema.value(), core::parametersToJson(parsed.value()), "rewritten");
        fuzz::require(written.isOk(), "accepted values survive being written");
      }
    }
  }
  return 0;
}
