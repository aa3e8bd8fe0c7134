#include "docksight/parameters.hpp"

#include <cmath>
#include <sstream>

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>

namespace docksight::core {

namespace {

template <typename T>
const T* valueAs(const std::map<std::string, ParameterValue>& values, const std::string& name) {
  const auto it = values.find(name);
  return it == values.end() ? nullptr : std::get_if<T>(&it->second);
}

std::string describe(const ParameterSpec& spec) { return "parameter '" + spec.name + "'"; }

}  // namespace

double ParameterSet::getDouble(const std::string& name, double fallback) const {
  if (const auto* d = valueAs<double>(values_, name)) return *d;
  if (const auto* i = valueAs<std::int64_t>(values_, name)) return static_cast<double>(*i);
  return fallback;
}

std::int64_t ParameterSet::getInt(const std::string& name, std::int64_t fallback) const {
  if (const auto* i = valueAs<std::int64_t>(values_, name)) return *i;
  if (const auto* d = valueAs<double>(values_, name)) return static_cast<std::int64_t>(std::llround(*d));
  return fallback;
}

bool ParameterSet::getBool(const std::string& name, bool fallback) const {
  if (const auto* b = valueAs<bool>(values_, name)) return *b;
  return fallback;
}

std::string ParameterSet::getString(const std::string& name, const std::string& fallback) const {
  if (const auto* s = valueAs<std::string>(values_, name)) return *s;
  return fallback;
}

void ParameterSet::merge(const ParameterSet& other) {
  for (const auto& [name, value] : other.values_) values_[name] = value;
}

std::string toString(ParameterType type) {
  switch (type) {
    case ParameterType::Bool: return "bool";
    case ParameterType::Int: return "int";
    case ParameterType::Double: return "double";
    case ParameterType::String: return "string";
    case ParameterType::Choice: return "choice";
  }
  return "unknown";
}

std::string toString(const ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) {
    std::ostringstream out;
    out.precision(10);
    out << *d;
    return out.str();
  }
  return std::get<std::string>(value);
}

const ParameterSpec* findSpec(const ParameterSchema& schema, const std::string& name) {
  for (const auto& spec : schema)
    if (spec.name == name) return &spec;
  return nullptr;
}

ParameterSet defaults(const ParameterSchema& schema) {
  ParameterSet set;
  for (const auto& spec : schema) set.set(spec.name, spec.default_value);
  return set;
}

Result<ParameterValue> validateValue(const ParameterSpec& spec, const ParameterValue& value) {
  const auto range_check = [&spec](double number) -> Status {
    if (!std::isfinite(number)) return Status::error(describe(spec) + " must be a finite number");
    if (spec.min && number < *spec.min)
      return Status::error(describe(spec) + " = " + toString(ParameterValue{number}) + " is below the minimum " +
                           toString(ParameterValue{*spec.min}));
    if (spec.max && number > *spec.max)
      return Status::error(describe(spec) + " = " + toString(ParameterValue{number}) + " is above the maximum " +
                           toString(ParameterValue{*spec.max}));
    return Status::ok();
  };
  switch (spec.type) {
    case ParameterType::Bool:
      if (std::holds_alternative<bool>(value)) return value;
      return Status::error(describe(spec) + " must be true or false");
    case ParameterType::Int: {
      std::int64_t integer = 0;
      if (const auto* i = std::get_if<std::int64_t>(&value)) {
        integer = *i;
      } else if (const auto* d = std::get_if<double>(&value)) {
        if (!std::isfinite(*d) || std::floor(*d) != *d || std::abs(*d) > 9.0e15)
          return Status::error(describe(spec) + " must be a whole number");
        integer = static_cast<std::int64_t>(*d);
      } else {
        return Status::error(describe(spec) + " must be a whole number");
      }
      if (auto s = range_check(static_cast<double>(integer)); !s) return s;
      return ParameterValue{integer};
    }
    case ParameterType::Double: {
      double number = 0.0;
      if (const auto* d = std::get_if<double>(&value)) number = *d;
      else if (const auto* i = std::get_if<std::int64_t>(&value)) number = static_cast<double>(*i);
      else return Status::error(describe(spec) + " must be a number");
      if (auto s = range_check(number); !s) return s;
      return ParameterValue{number};
    }
    case ParameterType::String:
      if (std::holds_alternative<std::string>(value)) return value;
      return Status::error(describe(spec) + " must be a string");
    case ParameterType::Choice: {
      const auto* text = std::get_if<std::string>(&value);
      if (!text) return Status::error(describe(spec) + " must be one of its choices (a string)");
      for (const auto& choice : spec.choices)
        if (choice == *text) return value;
      std::string all;
      for (const auto& choice : spec.choices) all += (all.empty() ? "" : ", ") + choice;
      return Status::error(describe(spec) + " = '" + *text + "' is not one of: " + all);
    }
  }
  return Status::error(describe(spec) + " has an unknown type");
}

Result<ParameterSet> validate(const ParameterSchema& schema, const ParameterSet& values) {
  ParameterSet checked;
  for (const auto& [name, value] : values.values()) {
    const ParameterSpec* spec = findSpec(schema, name);
    if (!spec) return Status::error("unknown parameter '" + name + "'");
    auto result = validateValue(*spec, value);
    if (!result) return result.status();
    checked.set(name, std::move(result).value());
  }
  return checked;
}

namespace {

Result<ParameterValue> valueFromJson(const QJsonValue& json, const std::string& what) {
  if (json.isBool()) return ParameterValue{json.toBool()};
  if (json.isDouble()) {
    const double number = json.toDouble();
    // JSON integers arrive as doubles; keep them whole so Int specs accept them.
    if (std::isfinite(number) && std::floor(number) == number && std::abs(number) < 9.0e15)
      return ParameterValue{static_cast<std::int64_t>(number)};
    return ParameterValue{number};
  }
  if (json.isString()) return ParameterValue{json.toString().toStdString()};
  return Status::error(what + " must be a boolean, number or string");
}

std::optional<ParameterType> typeFromString(const QString& text) {
  if (text == QLatin1String("bool")) return ParameterType::Bool;
  if (text == QLatin1String("int")) return ParameterType::Int;
  if (text == QLatin1String("double")) return ParameterType::Double;
  if (text == QLatin1String("string")) return ParameterType::String;
  if (text == QLatin1String("choice")) return ParameterType::Choice;
  return std::nullopt;
}

}  // namespace

Result<ParameterSchema> schemaFromJson(const QJsonValue& json) {
  if (json.isUndefined() || json.isNull()) return ParameterSchema{};
  if (!json.isArray()) return Status::error("'parameters' must be an array");
  ParameterSchema schema;
  const QJsonArray array = json.toArray();
  for (qsizetype index = 0; index < array.size(); ++index) {
    const std::string where = "parameters[" + std::to_string(index) + "]";
    if (!array[index].isObject()) return Status::error(where + " must be an object");
    const QJsonObject object = array[index].toObject();
    for (auto it = object.begin(); it != object.end(); ++it) {
      static const QStringList known{"name", "type", "default", "min", "max", "unit", "help", "choices"};
      if (!known.contains(it.key())) return Status::error(where + ": unknown key '" + it.key().toStdString() + "'");
    }
    ParameterSpec spec;
    spec.name = object.value(QLatin1String("name")).toString().toStdString();
    if (spec.name.empty()) return Status::error(where + ": 'name' must be a non-empty string");
    const std::string named = where + " ('" + spec.name + "')";
    const auto type = typeFromString(object.value(QLatin1String("type")).toString());
    if (!type) return Status::error(named + ": 'type' must be bool, int, double, string or choice");
    spec.type = *type;
    for (const char* bound : {"min", "max"}) {
      const QJsonValue v = object.value(QLatin1String(bound));
      if (v.isUndefined()) continue;
      if (!v.isDouble() || (spec.type != ParameterType::Int && spec.type != ParameterType::Double))
        return Status::error(named + ": '" + bound + "' must be a number and only for int or double");
      (std::string(bound) == "min" ? spec.min : spec.max) = v.toDouble();
    }
    if (spec.min && spec.max && *spec.min > *spec.max) return Status::error(named + ": 'min' exceeds 'max'");
    spec.unit = object.value(QLatin1String("unit")).toString().toStdString();
    spec.help = object.value(QLatin1String("help")).toString().toStdString();
    if (spec.type == ParameterType::Choice) {
      const QJsonValue choices = object.value(QLatin1String("choices"));
      if (!choices.isArray() || choices.toArray().isEmpty())
        return Status::error(named + ": a choice needs a non-empty 'choices' array");
      for (const auto& c : choices.toArray()) {
        if (!c.isString()) return Status::error(named + ": 'choices' must be strings");
        spec.choices.push_back(c.toString().toStdString());
      }
    }
    auto default_value = valueFromJson(object.value(QLatin1String("default")), named + ": 'default'");
    if (!default_value) return default_value.status();
    auto checked = validateValue(spec, default_value.value());
    if (!checked) return Status::error(named + ": default: " + checked.error());
    spec.default_value = std::move(checked).value();
    if (findSpec(schema, spec.name)) return Status::error(named + ": duplicate parameter name");
    schema.push_back(std::move(spec));
  }
  return schema;
}

Result<ParameterSet> parametersFromJson(const ParameterSchema& schema, const QJsonObject& json,
                                        const std::string& context) {
  ParameterSet values;
  for (auto it = json.begin(); it != json.end(); ++it) {
    const std::string name = it.key().toStdString();
    const ParameterSpec* spec = findSpec(schema, name);
    if (!spec) return Status::error(context + ": unknown parameter '" + name + "'");
    auto raw = valueFromJson(it.value(), context + ": '" + name + "'");
    if (!raw) return raw.status();
    auto checked = validateValue(*spec, raw.value());
    if (!checked) return Status::error(context + ": " + checked.error());
    values.set(name, std::move(checked).value());
  }
  return values;
}

QJsonObject parametersToJson(const ParameterSet& values) {
  QJsonObject json;
  for (const auto& [name, value] : values.values()) {
    const QString key = QString::fromStdString(name);
    if (const auto* b = std::get_if<bool>(&value)) json.insert(key, *b);
    else if (const auto* i = std::get_if<std::int64_t>(&value)) json.insert(key, static_cast<qint64>(*i));
    else if (const auto* d = std::get_if<double>(&value)) json.insert(key, *d);
    else json.insert(key, QString::fromStdString(std::get<std::string>(value)));
  }
  return json;
}

Result<ParameterSchema> schemaFromMetadataJson(const std::string& metadata_json) {
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(metadata_json), &error);
  if (error.error != QJsonParseError::NoError || !document.isObject())
    return Status::error("plugin metadata is not a JSON object: " + error.errorString().toStdString());
  return schemaFromJson(document.object().value("parameters"));
}

}  // namespace docksight::core
