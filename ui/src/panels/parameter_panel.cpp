#include "docksight/ui/panels/parameter_panel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QToolBox>
#include <QVBoxLayout>

#include "docksight/ui/panels/parameter_variant.hpp"

namespace docksight::ui {

namespace {

// Enough decimals to step through the range in about a thousand steps, at least two.
int decimalsFor(const core::ParameterSpec& spec) {
  if (spec.min && spec.max && *spec.max > *spec.min) {
    const double span = *spec.max - *spec.min;
    return std::clamp(static_cast<int>(std::ceil(3.0 - std::log10(span))), 2, 6);
  }
  return 4;
}

QString tooltipFor(const core::ParameterSpec& spec) {
  QString tip = QString::fromStdString(spec.help);
  if (spec.min || spec.max)
    tip += QStringLiteral("\nrange %1 .. %2")
               .arg(spec.min ? QString::number(*spec.min) : QStringLiteral("-inf"),
                    spec.max ? QString::number(*spec.max) : QStringLiteral("inf"));
  if (!spec.unit.empty()) tip += QStringLiteral(" %1").arg(QString::fromStdString(spec.unit));
  tip += QStringLiteral("\ndefault %1").arg(QString::fromStdString(core::toString(spec.default_value)));
  return tip;
}

// Equal as the schema means it: numbers by value (an int default against a double reading),
// everything else exactly.
bool sameValue(const core::ParameterValue& a, const core::ParameterValue& b) {
  const auto number = [](const core::ParameterValue& v) -> std::optional<double> {
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return std::nullopt;
  };
  const auto na = number(a);
  const auto nb = number(b);
  if (na && nb) return *na == *nb || std::abs(*na - *nb) <= 1e-12 * std::max(std::abs(*na), std::abs(*nb));
  return a == b;
}

}  // namespace

ParameterPanel::ParameterPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("parameterPanel"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  pages_ = new QToolBox(this);
  layout->addWidget(pages_, 1);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("parameterStatus"));
  status_->setWordWrap(true);
  status_->setStyleSheet(QStringLiteral("color: #c03030"));
  layout->addWidget(status_);
}

std::vector<std::string> ParameterPanel::owners() const { return owners_; }

QWidget* ParameterPanel::editor(const std::string& owner, const std::string& name) const {
  const auto found = entries_.find({owner, name});
  return found == entries_.end() ? nullptr : found->second.editor;
}

void ParameterPanel::setSchemas(const std::vector<OwnerSchema>& owners) {
  while (pages_->count() > 0) {
    QWidget* page = pages_->widget(0);
    pages_->removeItem(0);
    delete page;
  }
  entries_.clear();
  reset_buttons_.clear();
  owners_.clear();
  status_->clear();
  for (const auto& [owner, schema] : owners) {
    owners_.push_back(owner);
    auto* scroll = new QScrollArea();
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* page = new QWidget(scroll);
    auto* form = new QFormLayout(page);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    if (schema.empty()) form->addRow(new QLabel(tr("No parameters."), page));
    for (const auto& spec : schema) {
      QWidget* editor = makeEditor(owner, spec, page);
      auto* label = new QLabel(QString::fromStdString(spec.name), page);
      label->setObjectName(QStringLiteral("%1/%2/label").arg(QString::fromStdString(owner), QString::fromStdString(spec.name)));
      label->setToolTip(tooltipFor(spec));
      form->addRow(label, editor);
      entries_[{owner, spec.name}] = Entry{editor, label, spec, false};
      showValue(editor, spec, spec.default_value);
    }
    if (!schema.empty()) {
      auto* reset = new QPushButton(tr("Reset to defaults"), page);
      reset->setObjectName(QString::fromStdString(owner) + QStringLiteral("/reset"));
      reset->setToolTip(tr("Sends the default of every parameter of %1 that differs from it")
                            .arg(QString::fromStdString(owner)));
      reset->setEnabled(false);
      connect(reset, &QPushButton::clicked, this, [this, owner] { resetToDefaults(owner); });
      form->addRow(reset);
      reset_buttons_[owner] = reset;
    }
    scroll->setWidget(page);
    pages_->addItem(scroll, QStringLiteral("%1 (%2)").arg(QString::fromStdString(owner)).arg(schema.size()));
  }
}

QWidget* ParameterPanel::makeEditor(const std::string& owner, const core::ParameterSpec& spec, QWidget* parent) {
  const QString owner_text = QString::fromStdString(owner);
  const QString name_text = QString::fromStdString(spec.name);
  const auto emitValue = [this, owner, name = spec.name, owner_text, name_text](const QVariant& value) {
    status_->clear();
    if (entries_.count({owner, name}) > 0) markChanged(owner, name, fromVariant(value));
    Q_EMIT parameterEdited(owner_text, name_text, value);
  };
  QWidget* editor = nullptr;
  const QString suffix = spec.unit.empty() ? QString() : QStringLiteral(" ") + QString::fromStdString(spec.unit);
  switch (spec.type) {
    case core::ParameterType::Double: {
      auto* box = new QDoubleSpinBox(parent);
      box->setDecimals(decimalsFor(spec));
      box->setRange(spec.min.value_or(-1.0e12), spec.max.value_or(1.0e12));
      box->setSuffix(suffix);
      box->setKeyboardTracking(false);
      box->setAccelerated(true);
      if (spec.min && spec.max) box->setSingleStep(std::max((*spec.max - *spec.min) / 100.0, std::pow(10.0, -box->decimals())));
      connect(box, &QDoubleSpinBox::valueChanged, this, [emitValue](double value) { emitValue(QVariant(value)); });
      editor = box;
      break;
    }
    case core::ParameterType::Int: {
      auto* box = new QSpinBox(parent);
      const double int_min = static_cast<double>(std::numeric_limits<int>::min());
      const double int_max = static_cast<double>(std::numeric_limits<int>::max());
      box->setRange(static_cast<int>(std::clamp(spec.min.value_or(int_min), int_min, int_max)),
                    static_cast<int>(std::clamp(spec.max.value_or(int_max), int_min, int_max)));
      box->setSuffix(suffix);
      box->setKeyboardTracking(false);
      connect(box, &QSpinBox::valueChanged, this,
              [emitValue](int value) { emitValue(QVariant(static_cast<qlonglong>(value))); });
      editor = box;
      break;
    }
    case core::ParameterType::Bool: {
      auto* box = new QCheckBox(parent);
      connect(box, &QCheckBox::toggled, this, [emitValue](bool on) { emitValue(QVariant(on)); });
      editor = box;
      break;
    }
    case core::ParameterType::Choice: {
      auto* box = new QComboBox(parent);
      for (const auto& choice : spec.choices) box->addItem(QString::fromStdString(choice));
      connect(box, &QComboBox::currentTextChanged, this,
              [emitValue](const QString& text) { emitValue(QVariant(text)); });
      editor = box;
      break;
    }
    case core::ParameterType::String: {
      auto* line = new QLineEdit(parent);
      connect(line, &QLineEdit::editingFinished, this, [emitValue, line] {
        if (line->isModified()) emitValue(QVariant(line->text()));
        line->setModified(false);
      });
      editor = line;
      break;
    }
  }
  editor->setObjectName(owner_text + QLatin1Char('/') + name_text);
  editor->setToolTip(tooltipFor(spec));
  return editor;
}

void ParameterPanel::showValue(QWidget* editor, const core::ParameterSpec& spec, const core::ParameterValue& value) {
  const QSignalBlocker block(editor);
  const QVariant variant = toVariant(value);
  switch (spec.type) {
    case core::ParameterType::Double: static_cast<QDoubleSpinBox*>(editor)->setValue(variant.toDouble()); break;
    case core::ParameterType::Int: static_cast<QSpinBox*>(editor)->setValue(static_cast<int>(variant.toLongLong())); break;
    case core::ParameterType::Bool: static_cast<QCheckBox*>(editor)->setChecked(variant.toBool()); break;
    case core::ParameterType::Choice: static_cast<QComboBox*>(editor)->setCurrentText(variant.toString()); break;
    case core::ParameterType::String: {
      auto* line = static_cast<QLineEdit*>(editor);
      if (line->text() != variant.toString()) line->setText(variant.toString());
      break;
    }
  }
}

void ParameterPanel::setValues(const std::string& owner, const core::ParameterSet& values) {
  for (const auto& [name, value] : values.values()) {
    const auto found = entries_.find({owner, name});
    if (found == entries_.end()) continue;
    markChanged(owner, name, value);
    QWidget* editor = found->second.editor;
    if (editor->hasFocus()) continue;  // the operator is typing here
    showValue(editor, found->second.spec, value);
  }
}

void ParameterPanel::markChanged(const std::string& owner, const std::string& name, const core::ParameterValue& value) {
  Entry& entry = entries_.at({owner, name});
  const bool changed = !sameValue(value, entry.spec.default_value);
  if (changed != entry.changed) {
    entry.changed = changed;
    QFont font = entry.label->font();
    font.setBold(changed);
    entry.label->setFont(font);
    const QString text = QString::fromStdString(name);
    entry.label->setText(changed ? QStringLiteral("\u25CF ") + text : text);
    const QString tip = tooltipFor(entry.spec);
    entry.label->setToolTip(changed ? tr("changed from the default %1\n").arg(QString::fromStdString(
                                          core::toString(entry.spec.default_value))) + tip
                                    : tip);
  }
  if (const auto button = reset_buttons_.find(owner); button != reset_buttons_.end()) {
    bool any = false;
    for (const auto& [key, e] : entries_)
      if (key.first == owner && e.changed) any = true;
    button->second->setEnabled(any);
  }
}

bool ParameterPanel::isChanged(const std::string& owner, const std::string& name) const {
  const auto found = entries_.find({owner, name});
  return found != entries_.end() && found->second.changed;
}

QPushButton* ParameterPanel::resetButton(const std::string& owner) const {
  const auto found = reset_buttons_.find(owner);
  return found == reset_buttons_.end() ? nullptr : found->second;
}

void ParameterPanel::resetToDefaults(const std::string& owner) {
  status_->clear();
  const QString owner_text = QString::fromStdString(owner);
  for (auto& [key, entry] : entries_) {
    if (key.first != owner || !entry.changed) continue;
    showValue(entry.editor, entry.spec, entry.spec.default_value);
    markChanged(key.first, key.second, entry.spec.default_value);
    Q_EMIT parameterEdited(owner_text, QString::fromStdString(key.second), toVariant(entry.spec.default_value));
  }
}

void ParameterPanel::showCommandFailure(const QString& message) { status_->setText(message); }

}  // namespace docksight::ui
