#pragma once
// The parameter owners that are parts of the pipeline rather than plugins. A plugin owns its
// parameters under its id; these names are reserved for the pipeline's own stages.
#include <array>
#include <string_view>

namespace docksight::core {

inline constexpr std::string_view kFusionOwner = "fusion";
inline constexpr std::string_view kTrackerOwner = "tracker";
inline constexpr std::string_view kPipelineOwner = "pipeline";
inline constexpr std::array<std::string_view, 3> kCoreParameterOwners{kFusionOwner, kTrackerOwner, kPipelineOwner};

inline bool isCoreParameterOwner(std::string_view owner) {
  for (std::string_view core_owner : kCoreParameterOwners)
    if (owner == core_owner) return true;
  return false;
}

}  // namespace docksight::core
