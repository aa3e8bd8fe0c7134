#include "docksight/io/json_file.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace docksight::core {

Result<QJsonObject> parseJsonObject(const QByteArray& text, const std::string& context) {
  QJsonParseError error;
  const QJsonDocument document = QJsonDocument::fromJson(text, &error);
  if (error.error != QJsonParseError::NoError)
    return Status::error(context + ": not valid JSON at offset " + std::to_string(error.offset) + ": " +
                         error.errorString().toStdString());
  if (!document.isObject()) return Status::error(context + ": the top level must be a JSON object");
  return document.object();
}

Result<QJsonObject> readJsonObject(const std::string& path) {
  QFile file(QString::fromStdString(path));
  if (!file.exists()) return Status::error(path + ": no such file");
  if (!file.open(QIODevice::ReadOnly)) return Status::error(path + ": cannot read: " + file.errorString().toStdString());
  return parseJsonObject(file.readAll(), path);
}

Status writeFileAtomically(const std::string& path, const std::string& contents) {
  // QSaveFile writes a temporary file in the same directory and renames it on commit().
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly)) return Status::error(path + ": cannot write: " + file.errorString().toStdString());
  if (file.write(contents.data(), static_cast<qint64>(contents.size())) != static_cast<qint64>(contents.size())) {
    file.cancelWriting();
    return Status::error(path + ": write failed: " + file.errorString().toStdString());
  }
  if (!file.commit()) return Status::error(path + ": cannot replace the file: " + file.errorString().toStdString());
  return Status::ok();
}

Status writeJsonAtomically(const std::string& path, const QJsonObject& object) {
  return writeFileAtomically(path, QJsonDocument(object).toJson(QJsonDocument::Indented).toStdString());
}

JsonFields::JsonFields(const QJsonObject& object, std::string context)
    : object_(object), context_(std::move(context)) {}

Status JsonFields::fieldError(const char* key, const std::string& reason) const {
  return Status::error(context_ + ": '" + key + "' " + reason);
}

namespace {

std::string rangeText(double min, double max) {
  const auto fmt = [](double v) {
    if (v == std::numeric_limits<double>::infinity()) return std::string("inf");
    if (v == -std::numeric_limits<double>::infinity()) return std::string("-inf");
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "[" + fmt(min) + ", " + fmt(max) + "]";
}

}  // namespace

Result<double> JsonFields::requiredNumber(const char* key, double min, double max) {
  const QJsonValue v = value(key);
  if (v.isUndefined()) return fieldError(key, "is missing");
  if (!v.isDouble()) return fieldError(key, "must be a number");
  const double number = v.toDouble();
  if (!std::isfinite(number)) return fieldError(key, "must be finite");
  if (number < min || number > max)
    return fieldError(key, "= " + shortNumber(number) + " is outside " + rangeText(min, max));
  return number;
}

Result<double> JsonFields::optionalNumber(const char* key, double fallback, double min, double max) {
  if (!has(key)) return fallback;
  return requiredNumber(key, min, max);
}

Result<int> JsonFields::requiredInt(const char* key, int min, int max) {
  auto number = requiredNumber(key, min, max);
  if (!number) return number.status();
  if (std::floor(number.value()) != number.value()) return fieldError(key, "must be a whole number");
  return static_cast<int>(number.value());
}

Result<std::string> JsonFields::requiredString(const char* key) {
  const QJsonValue v = value(key);
  if (v.isUndefined()) return fieldError(key, "is missing");
  if (!v.isString()) return fieldError(key, "must be a string");
  return v.toString().toStdString();
}

Result<std::string> JsonFields::optionalString(const char* key, const std::string& fallback) {
  if (!has(key)) return fallback;
  return requiredString(key);
}

Result<std::vector<double>> JsonFields::numberArray(const char* key, std::size_t size, double min, double max,
                                                    bool required) {
  const QJsonValue v = value(key);
  if (v.isUndefined()) {
    if (required) return fieldError(key, "is missing");
    return std::vector<double>{};
  }
  if (!v.isArray()) return fieldError(key, "must be an array of " + std::to_string(size) + " numbers");
  const QJsonArray array = v.toArray();
  if (static_cast<std::size_t>(array.size()) != size)
    return fieldError(key, "must have " + std::to_string(size) + " elements, not " + std::to_string(array.size()));
  std::vector<double> numbers;
  for (const auto& element : array) {
    if (!element.isDouble() || !std::isfinite(element.toDouble()))
      return fieldError(key, "must contain only finite numbers");
    const double number = element.toDouble();
    if (number < min || number > max)
      return fieldError(key, "element " + shortNumber(number) + " is outside " + rangeText(min, max));
    numbers.push_back(number);
  }
  return numbers;
}

Status JsonFields::rejectUnknownKeys(std::initializer_list<const char*> known) const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    bool found = false;
    for (const char* k : known) found = found || it.key() == QLatin1String(k);
    if (!found) return Status::error(context_ + ": unknown key '" + it.key().toStdString() + "'");
  }
  return Status::ok();
}

}  // namespace docksight::core
