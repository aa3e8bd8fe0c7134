#pragma once
// Named, typed parameters. Every tunable number of every plugin is declared in the plugin's
// metadata as a ParameterSpec; the console builds its tuning panels from the specs, the
// configuration file stores values by name, and the tracker's stage schedule overrides them by
// name.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "docksight/status.hpp"

class QJsonObject;
class QJsonValue;

namespace docksight::core {

enum class ParameterType { Bool = 1, Int, Double, String, Choice };

using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParameterSpec final {
  std::string name;
  ParameterType type = ParameterType::Double;
  ParameterValue default_value = 0.0;
  std::optional<double> min;  // Int and Double only
  std::optional<double> max;
  std::string unit;
  std::string help;
  std::vector<std::string> choices;  // Choice only
};

using ParameterSchema = std::vector<ParameterSpec>;

// Parameter values by name. Accessors take the default from the caller so that a plugin
// reads a value in one line; set() is only for values already checked against the schema.
class ParameterSet final {
 public:
  void set(const std::string& name, ParameterValue value) { values_[name] = std::move(value); }
  bool contains(const std::string& name) const { return values_.count(name) != 0; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }
  bool empty() const { return values_.empty(); }

  double getDouble(const std::string& name, double fallback) const;
  std::int64_t getInt(const std::string& name, std::int64_t fallback) const;
  bool getBool(const std::string& name, bool fallback) const;
  std::string getString(const std::string& name, const std::string& fallback) const;

  // Values of `other` replace ours.
  void merge(const ParameterSet& other);

 private:
  std::map<std::string, ParameterValue> values_;
};

std::string toString(ParameterType type);
std::string toString(const ParameterValue& value);

const ParameterSpec* findSpec(const ParameterSchema& schema, const std::string& name);
// Every parameter at its default.
ParameterSet defaults(const ParameterSchema& schema);
// Checks one value against its spec (type, range, choices, finite); Int accepts whole doubles
// and Double accepts ints. On success returns the value converted to the spec's type.
Result<ParameterValue> validateValue(const ParameterSpec& spec, const ParameterValue& value);
// Checks every value of `values` (unknown names are errors); all or nothing.
Result<ParameterSet> validate(const ParameterSchema& schema, const ParameterSet& values);

// JSON: a schema is an array of {name, type, default, min, max, unit, help, choices}.
Result<ParameterSchema> schemaFromJson(const QJsonValue& json);
// A JSON object of name: value checked against the schema; `context` prefixes messages.
Result<ParameterSet> parametersFromJson(const ParameterSchema& schema, const QJsonObject& json,
                                        const std::string& context);
QJsonObject parametersToJson(const ParameterSet& values);
// The schema of a plugin's whole metadata document ({"id": ..., "parameters": [...]}), the file
// Qt embeds in the plugin, so that the plugin's C++ reads the same declaration the host does.
Result<ParameterSchema> schemaFromMetadataJson(const std::string& metadata_json);

}  // namespace docksight::core
