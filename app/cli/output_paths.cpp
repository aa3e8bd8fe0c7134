#include "output_paths.hpp"

#include "docksight/io/output_file.hpp"
#include "docksight/io/sequence.hpp"

namespace docksight::cli {

core::Status checkOutputPaths(const std::vector<NamedPath>& outputs, const std::vector<NamedPath>& input_files,
                              const std::vector<NamedPath>& input_directories) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& output = outputs[i];
    for (std::size_t j = 0; j < i; ++j)
      if (core::sameFile(output.path, outputs[j].path))
        return core::Status::error(output.option + " " + output.path + " is the file " + outputs[j].option +
                                   " writes too");
    for (const NamedPath& input : input_files)
      if (core::sameFile(output.path, input.path))
        return core::Status::error(output.option + " " + output.path + " is the input " + input.option +
                                   "; it would be overwritten");
    for (const NamedPath& directory : input_directories)
      if (core::isSequenceFile(directory.path, output.path))
        return core::Status::error(output.option + " " + output.path + " is a file of the input sequence " +
                                   directory.path + "; it would be overwritten");
  }
  return core::Status::ok();
}

}  // namespace docksight::cli
