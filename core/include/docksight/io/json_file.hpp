#pragma once
// Reading and writing the JSON files DockSight's formats are built on. Every message names the
// file, and field checks name the field and the reason.
#include <string>

#include <QByteArray>
#include <QJsonObject>
#include <QJsonValue>

#include "docksight/status.hpp"

namespace docksight::core {

// A JSON document whose top level is an object; `context` (a file name) begins every message.
Result<QJsonObject> parseJsonObject(const QByteArray& text, const std::string& context);
Result<QJsonObject> readJsonObject(const std::string& path);
// Writes to a temporary file beside `path` and renames it over `path`: readers never see a
// half-written file, and a failure leaves the old file untouched.
Status writeFileAtomically(const std::string& path, const std::string& contents);
Status writeJsonAtomically(const std::string& path, const QJsonObject& object);

// Field access with validation; `context` is "<file>: <object path>" for messages.
class JsonFields final {
 public:
  JsonFields(const QJsonObject& object, std::string context);

  Result<double> requiredNumber(const char* key, double min, double max);
  Result<double> optionalNumber(const char* key, double fallback, double min, double max);
  Result<int> requiredInt(const char* key, int min, int max);
  Result<std::string> requiredString(const char* key);
  Result<std::string> optionalString(const char* key, const std::string& fallback);
  // Number arrays of a fixed size, each element in [min, max].
  Result<std::vector<double>> numberArray(const char* key, std::size_t size, double min, double max,
                                          bool required);
  bool has(const char* key) const { return object_.contains(QLatin1String(key)); }
  QJsonValue value(const char* key) const { return object_.value(QLatin1String(key)); }
  // Error naming every key of the object that is not in `known`.
  Status rejectUnknownKeys(std::initializer_list<const char*> known) const;
  Status fieldError(const char* key, const std::string& reason) const;
  const std::string& context() const { return context_; }

 private:
  QJsonObject object_;
  std::string context_;
};

}  // namespace docksight::core
