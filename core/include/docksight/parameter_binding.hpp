#pragma once
// One declaration per parameter. A parameter's name, type, default, range, unit and help live
// in one schema: a plugin's metadata.json, or a core owner's table of declarations. The owner's
// settings struct is filled from validated values by ParameterBinder, a table of
// name -> member, so that no owner writes a mapping function, repeats a default or re-checks a
// range the schema states.
//
//   // A plugin: the schema comes from its metadata; each name is bound to a member once.
//   const ParameterBinder<ThresholdParameters> binder(schemaFromMetadataJson(kMetadataJson), {
//       {"percentile", &ThresholdParameters::percentile},
//       {"bright_fraction", {&ThresholdParameters::certainty, &ThresholdCertaintyRules::bright_fraction}},
//       {"channel", ParameterField<ThresholdParameters>::choice(&ThresholdParameters::channel, channels)}});
//
//   // A core owner: spec and member in one line each.
//   using Declare = ParameterDeclarations<FusionParameters>;
//   const ParameterBinder<FusionParameters> binder({
//       Declare::real("separation_px", &FusionParameters::separation_px, 6.0, 0.0, 500.0, "px", "..."),
//   });
//
// The binder checks itself when built: every schema parameter is bound, every binding names a
// schema parameter, and each member's C++ type suits the parameter's type (a choice bound to an
// enum knows every choice). A binder that fails those checks is a programming error reported by
// status() and by every apply().
#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

// Where one parameter's value lives in a settings struct, and how it is converted.
template <typename Settings>
class ParameterField final {
 public:
  // A member of Settings: bool, an integer type, double, or std::string. Implicit so that a
  // binding reads {"name", &Settings::member}.
  template <typename Member>
  ParameterField(Member Settings::*member)  // NOLINT(google-explicit-constructor)
      : ParameterField(makeScalar<Member>([member](Settings& s) -> Member& { return s.*member; },
                                          [member](const Settings& s) -> const Member& { return s.*member; })) {}

  // A member of a struct member: {&Settings::group, &Group::member}.
  template <typename Group, typename Member>
  ParameterField(Group Settings::*group, Member Group::*member)
      : ParameterField(makeScalar<Member>(
            [group, member](Settings& s) -> Member& { return (s.*group).*member; },
            [group, member](const Settings& s) -> const Member& { return (s.*group).*member; })) {}

  // An enum member set from a choice parameter: the choice strings and the value each means.
  template <typename Enum>
    requires std::is_enum_v<Enum>
  static ParameterField choice(Enum Settings::*member, std::vector<std::pair<std::string, Enum>> values) {
    ParameterField field;
    field.types_ = {ParameterType::Choice};
    std::vector<std::string> names;
    for (const auto& [name, value] : values) names.push_back(name);
    field.choices_ = names;
    field.write_ = [member, values](Settings& s, const ParameterValue& v) -> bool {
      const auto* text = std::get_if<std::string>(&v);
      if (!text) return false;
      for (const auto& [name, value] : values) {
        if (name == *text) {
          s.*member = value;
          return true;
        }
      }
      return false;
    };
    field.read_ = [member, values](const Settings& s) -> ParameterValue {
      for (const auto& [name, value] : values)
        if (value == s.*member) return name;
      return std::string();
    };
    return field;
  }

  // The schema types this member can hold, and for an enum choice the choices it knows.
  const std::vector<ParameterType>& types() const { return types_; }
  const std::vector<std::string>& enumChoices() const { return choices_; }
  // `value` was validated against the spec: false only when the member cannot take it.
  bool write(Settings& settings, const ParameterValue& value) const { return write_(settings, value); }
  ParameterValue read(const Settings& settings) const { return read_(settings); }

 private:
  ParameterField() = default;

  template <typename Member, typename Get, typename GetConst>
  static ParameterField makeScalar(Get get, GetConst get_const) {
    ParameterField field;
    if constexpr (std::is_same_v<Member, bool>) {
      field.types_ = {ParameterType::Bool};
      field.write_ = [get](Settings& s, const ParameterValue& v) {
        const auto* b = std::get_if<bool>(&v);
        if (b) get(s) = *b;
        return b != nullptr;
      };
      field.read_ = [get_const](const Settings& s) -> ParameterValue { return get_const(s); };
    } else if constexpr (std::is_integral_v<Member>) {
      field.types_ = {ParameterType::Int};
      field.write_ = [get](Settings& s, const ParameterValue& v) {
        const auto* i = std::get_if<std::int64_t>(&v);
        if (!i || !std::in_range<Member>(*i)) return false;
        get(s) = static_cast<Member>(*i);
        return true;
      };
      field.read_ = [get_const](const Settings& s) -> ParameterValue {
        return static_cast<std::int64_t>(get_const(s));
      };
    } else if constexpr (std::is_floating_point_v<Member>) {
      field.types_ = {ParameterType::Double};
      field.write_ = [get](Settings& s, const ParameterValue& v) {
        const auto* d = std::get_if<double>(&v);
        if (d) get(s) = static_cast<Member>(*d);
        return d != nullptr;
      };
      field.read_ = [get_const](const Settings& s) -> ParameterValue { return static_cast<double>(get_const(s)); };
    } else if constexpr (std::is_same_v<Member, std::string>) {
      field.types_ = {ParameterType::String, ParameterType::Choice};
      field.write_ = [get](Settings& s, const ParameterValue& v) {
        const auto* text = std::get_if<std::string>(&v);
        if (text) get(s) = *text;
        return text != nullptr;
      };
      field.read_ = [get_const](const Settings& s) -> ParameterValue { return get_const(s); };
    } else {
      static_assert(std::is_same_v<Member, bool>, "a parameter member must be bool, an integer, a float or a string");
    }
    return field;
  }

  std::vector<ParameterType> types_;
  std::vector<std::string> choices_;
  std::function<bool(Settings&, const ParameterValue&)> write_;
  std::function<ParameterValue(const Settings&)> read_;
};

template <typename Settings>
struct ParameterBinding final {
  std::string name;
  ParameterField<Settings> field;
};

// A core owner's parameter: its spec and its member, declared together.
template <typename Settings>
struct DeclaredParameter final {
  ParameterSpec spec;
  ParameterField<Settings> field;
};

// Short forms for a core owner's table of declarations.
template <typename Settings>
struct ParameterDeclarations final {
  using Field = ParameterField<Settings>;

  static DeclaredParameter<Settings> real(std::string name, Field field, double value, double min, double max,
                                          std::string unit, std::string help) {
    return {ParameterSpec{.name = std::move(name), .type = ParameterType::Double, .default_value = value,
                          .min = min, .max = max, .unit = std::move(unit), .help = std::move(help), .choices = {}},
            std::move(field)};
  }
  static DeclaredParameter<Settings> integer(std::string name, Field field, std::int64_t value, double min,
                                             double max, std::string unit, std::string help) {
    return {ParameterSpec{.name = std::move(name), .type = ParameterType::Int, .default_value = value, .min = min,
                          .max = max, .unit = std::move(unit), .help = std::move(help), .choices = {}},
            std::move(field)};
  }
  static DeclaredParameter<Settings> flag(std::string name, Field field, bool value, std::string help) {
    return {ParameterSpec{.name = std::move(name), .type = ParameterType::Bool, .default_value = value,
                          .min = std::nullopt, .max = std::nullopt, .unit = {}, .help = std::move(help),
                          .choices = {}},
            std::move(field)};
  }
  static DeclaredParameter<Settings> text(std::string name, Field field, std::string value, std::string help) {
    return {ParameterSpec{.name = std::move(name), .type = ParameterType::String, .default_value = std::move(value),
                          .min = std::nullopt, .max = std::nullopt, .unit = {}, .help = std::move(help),
                          .choices = {}},
            std::move(field)};
  }
  // A choice bound to an enum takes its choices from the field; one bound to a string names them.
  static DeclaredParameter<Settings> choice(std::string name, Field field, std::string value, std::string help,
                                            std::vector<std::string> choices = {}) {
    if (choices.empty()) choices = field.enumChoices();
    return {ParameterSpec{.name = std::move(name), .type = ParameterType::Choice, .default_value = std::move(value),
                          .min = std::nullopt, .max = std::nullopt, .unit = {}, .help = std::move(help),
                          .choices = std::move(choices)},
            std::move(field)};
  }
};

template <typename Settings>
class ParameterBinder final {
 public:
  // A plugin's binder: the schema from its metadata, each of its names bound to a member.
  ParameterBinder(const Result<ParameterSchema>& schema, std::vector<ParameterBinding<Settings>> bindings) {
    if (!schema) {
      status_ = Status::error("the parameter schema does not parse: " + schema.error());
      return;
    }
    schema_ = schema.value();
    bindings_ = std::move(bindings);
    status_ = check();
  }

  // A core owner's binder: the schema is the declarations' specs.
  explicit ParameterBinder(std::vector<DeclaredParameter<Settings>> declarations) {
    for (auto& declared : declarations) {
      auto checked = validateValue(declared.spec, declared.spec.default_value);
      if (!checked) {
        status_ = Status::error("parameter '" + declared.spec.name + "': default: " + checked.error());
        return;
      }
      declared.spec.default_value = std::move(checked).value();
      schema_.push_back(declared.spec);
      bindings_.push_back({declared.spec.name, std::move(declared.field)});
    }
    status_ = check();
  }

  // Ok, or why this binder cannot be used (a mismatch between schema and struct).
  const Status& status() const { return status_; }
  const ParameterSchema& schema() const { return schema_; }

  // Every member at its schema default.
  Settings defaults() const {
    Settings settings{};
    if (status_) (void)writeAll(core::defaults(schema_), settings);
    return settings;
  }

  // `values` by name, checked against the schema (unknown names, wrong types and values out of
  // range are errors); names absent keep `base`'s values. All or nothing.
  Result<Settings> apply(const ParameterSet& values, Settings base) const {
    if (!status_) return status_;
    auto checked = validate(schema_, values);
    if (!checked) return checked.status();
    if (auto written = writeAll(checked.value(), base); !written) return written;
    return base;
  }

  // apply() into `settings` in place: on success they hold the new values, on failure they are
  // untouched and the message names `owner`.
  Status update(const ParameterSet& values, Settings& settings, const std::string& owner) const {
    auto next = apply(values, settings);
    if (!next) return Status::error(owner + ": " + next.error());
    settings = std::move(next).value();
    return Status::ok();
  }

  // Every parameter's value as `settings` holds it.
  ParameterSet valuesOf(const Settings& settings) const {
    ParameterSet values;
    for (const auto& binding : bindings_) values.set(binding.name, binding.field.read(settings));
    return values;
  }

 private:
  Status check() const {
    for (const auto& spec : schema_) {
      const ParameterBinding<Settings>* binding = find(spec.name);
      if (!binding) return Status::error("parameter '" + spec.name + "' is in the schema but bound to no member");
      const auto& types = binding->field.types();
      if (std::find(types.begin(), types.end(), spec.type) == types.end())
        return Status::error("parameter '" + spec.name + "' is a " + toString(spec.type) +
                             " in the schema; its member cannot hold one");
      const auto& known = binding->field.enumChoices();
      if (!known.empty()) {
        for (const auto& choice : spec.choices)
          if (std::find(known.begin(), known.end(), choice) == known.end())
            return Status::error("parameter '" + spec.name + "': choice '" + choice + "' means nothing to its member");
      }
    }
    for (std::size_t i = 0; i < bindings_.size(); ++i) {
      if (!findSpec(schema_, bindings_[i].name))
        return Status::error("a member is bound to '" + bindings_[i].name + "', which the schema does not declare");
      for (std::size_t j = 0; j < i; ++j)
        if (bindings_[j].name == bindings_[i].name)
          return Status::error("parameter '" + bindings_[i].name + "' is bound twice");
    }
    return Status::ok();
  }

  Status writeAll(const ParameterSet& checked, Settings& settings) const {
    for (const auto& [name, value] : checked.values()) {
      const ParameterBinding<Settings>* binding = find(name);
      if (!binding || !binding->field.write(settings, value))
        return Status::error("parameter '" + name + "' = " + toString(value) + " does not fit its member");
    }
    return Status::ok();
  }

  const ParameterBinding<Settings>* find(const std::string& name) const {
    for (const auto& binding : bindings_)
      if (binding.name == name) return &binding;
    return nullptr;
  }

  ParameterSchema schema_;
  std::vector<ParameterBinding<Settings>> bindings_;
  Status status_ = Status::ok();
};

}  // namespace docksight::core
