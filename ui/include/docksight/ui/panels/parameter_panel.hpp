#pragma once
// The tuning dock, built entirely from the parameter schemas: one page per owner (each
// detector, fusion, the tracker, the source, solver, identifier, filter), one editor per
// parameter chosen by its type (double, int, bool, string, choice), with its range, unit and
// help. An edit is sent at once (parameterEdited); values the pipeline changes itself (the
// tracker's stage schedule) are shown as they change, except in the editor being edited.
// A value that differs from the plugin's default is marked (a dot and a bold name, the default
// in the tooltip); each owner's page has "Reset to defaults", which sends the default of every
// changed parameter of that owner.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <QVariant>
#include <QWidget>

#include "docksight/parameters.hpp"

class QLabel;
class QPushButton;
class QToolBox;

namespace docksight::ui {

class ParameterPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit ParameterPanel(QWidget* parent = nullptr);

  using OwnerSchema = std::pair<std::string, core::ParameterSchema>;
  void setSchemas(const std::vector<OwnerSchema>& owners);
  void setValues(const std::string& owner, const core::ParameterSet& values);
  void showCommandFailure(const QString& message);

  // The editor of one parameter (objectName "owner/name"), nullptr when there is none.
  QWidget* editor(const std::string& owner, const std::string& name) const;
  std::vector<std::string> owners() const;
  // Whether the value shown differs from the schema's default.
  bool isChanged(const std::string& owner, const std::string& name) const;
  // The owner's "Reset to defaults" button, nullptr when there is no such owner.
  QPushButton* resetButton(const std::string& owner) const;
  // Sends the default of each of the owner's parameters whose value differs from it.
  void resetToDefaults(const std::string& owner);

 Q_SIGNALS:
  void parameterEdited(const QString& owner, const QString& name, const QVariant& value);

 private:
  QWidget* makeEditor(const std::string& owner, const core::ParameterSpec& spec, QWidget* parent);
  void showValue(QWidget* editor, const core::ParameterSpec& spec, const core::ParameterValue& value);
  void markChanged(const std::string& owner, const std::string& name, const core::ParameterValue& value);

  QToolBox* pages_ = nullptr;
  QLabel* status_ = nullptr;
  struct Entry {
    QWidget* editor = nullptr;
    QLabel* label = nullptr;
    core::ParameterSpec spec;
    bool changed = false;
  };
  std::map<std::pair<std::string, std::string>, Entry> entries_;
  std::map<std::string, QPushButton*> reset_buttons_;
  std::vector<std::string> owners_;
};

}  // namespace docksight::ui
