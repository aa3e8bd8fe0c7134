#include "parameter_owner_table.hpp"

namespace docksight::core {

Status ParameterOwnerTable::add(std::string owner, ParameterSchema schema, Apply apply) {
  if (owner.empty()) return Status::error("a parameter owner needs a name");
  if (find(owner)) return Status::error("two components of the pipeline are both called '" + owner + "'");
  entries_.push_back({std::move(owner), std::move(schema), std::move(apply)});
  return Status::ok();
}

std::vector<std::string> ParameterOwnerTable::owners() const {
  std::vector<std::string> names;
  names.reserve(entries_.size());
  for (const auto& entry : entries_) names.push_back(entry.owner);
  return names;
}

const ParameterSchema* ParameterOwnerTable::schemaOf(const std::string& owner) const {
  const Entry* entry = find(owner);
  return entry ? &entry->schema : nullptr;
}

Status ParameterOwnerTable::apply(const std::string& owner, const ParameterSet& values) const {
  const Entry* entry = find(owner);
  if (!entry) return Status::error("no component '" + owner + "'");
  return entry->apply(values);
}

const ParameterOwnerTable::Entry* ParameterOwnerTable::find(const std::string& owner) const {
  for (const auto& entry : entries_)
    if (entry.owner == owner) return &entry;
  return nullptr;
}

}  // namespace docksight::core
