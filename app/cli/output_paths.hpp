#pragma once
// What a command will write must not be what it reads, nor what another of its outputs is.
#include <string>
#include <vector>

#include "docksight/status.hpp"

namespace docksight::cli {

struct NamedPath final {
  std::string option;  // e.g. "--out"
  std::string path;
};

// Refuses two outputs naming the same file, an output that is one of `input_files`, and an
// output that is a file of a sequence directory among `input_directories`.
core::Status checkOutputPaths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& input_files,
                              const std::vector<NamedPath>& input_directories);

}  // namespace docksight::cli
