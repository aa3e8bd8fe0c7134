#include "docksight/ui/panels/parameter_variant.hpp"

#include <QString>

namespace docksight::ui {

QVariant toVariant(const core::ParameterValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return QVariant(*b);
  if (const auto* i = std::get_if<std::int64_t>(&value)) return QVariant(static_cast<qlonglong>(*i));
  if (const auto* d = std::get_if<double>(&value)) return QVariant(*d);
  return QVariant(QString::fromStdString(std::get<std::string>(value)));
}

core::ParameterValue fromVariant(const QVariant& value) {
  switch (value.typeId()) {
    case QMetaType::Bool:
      return value.toBool();
    case QMetaType::Int:
    case QMetaType::LongLong:
    case QMetaType::UInt:
    case QMetaType::ULongLong:
      return static_cast<std::int64_t>(value.toLongLong());
    case QMetaType::Double:
    case QMetaType::Float:
      return value.toDouble();
    default:
      return value.toString().toStdString();
  }
}

}  // namespace docksight::ui
