#pragma once
// ParameterValue <-> QVariant, so that panels can carry values in Qt signals.
#include <QVariant>

#include "docksight/parameters.hpp"

namespace docksight::ui {

QVariant toVariant(const core::ParameterValue& value);
// bool, integers, doubles and strings; anything else becomes its string form.
core::ParameterValue fromVariant(const QVariant& value);

}  // namespace docksight::ui
