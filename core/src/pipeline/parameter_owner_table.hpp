#pragma once
// The pipeline's parameter owners in one table: each owner's name, schema and how values reach
// it. Routing a parameter is a lookup here, whatever the owner is (a plugin, fusion, the
// tracker, the pipeline itself).
#include <functional>
#include <string>
#include <vector>

#include "docksight/parameters.hpp"
#include "docksight/status.hpp"

namespace docksight::core {

class ParameterOwnerTable final {
 public:
  // Receives every value in force for the owner (defaults, configured, scheduled).
  using Apply = std::function<Status(const ParameterSet& values)>;

  // Owners keep the order they were added in; a second owner of the same name is refused.
  Status add(std::string owner, ParameterSchema schema, Apply apply);

  std::vector<std::string> owners() const;
  const ParameterSchema* schemaOf(const std::string& owner) const;
  Status apply(const std::string& owner, const ParameterSet& values) const;

 private:
  struct Entry final {
    std::string owner;
    ParameterSchema schema;
    Apply apply;
  };
  const Entry* find(const std::string& owner) const;

  std::vector<Entry> entries_;
};

}  // namespace docksight::core
