#pragma once
// An output file that a failed run never destroys. Text is written to a temporary file beside
// the target and renamed over it by commit(), so the target holds either its old contents or
// the whole new file, never a part; dropped without commit() (an error, a crash), the
// temporary file goes and the target is untouched. A target that exists and is not a regular
// file (a device such as /dev/stdout or /dev/full, a pipe) is written directly. Every write,
// the final flush, the sync and the close are checked.
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "docksight/status.hpp"

namespace docksight::core {

class OutputFile final {
 public:
  static Result<std::unique_ptr<OutputFile>> create(const std::string& path);
  ~OutputFile();  // without commit(): the temporary file is removed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  Status write(std::string_view text);
  // Hands what was written to the operating system (it is still not at the target's name).
  Status flush();
  // Flush, sync, close, and rename over the target. Once only; writes after it are errors.
  Status commit();

  const std::string& path() const { return path_; }

 private:
  OutputFile() = default;
  void discard();

  std::string path_;       // the target
  std::string temporary_;  // empty when writing the target directly
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

// True when `a` and `b` name the same existing file, or the same path once made absolute.
bool sameFile(const std::string& a, const std::string& b);

}  // namespace docksight::core
