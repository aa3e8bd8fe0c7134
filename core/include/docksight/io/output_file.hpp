#pragma once
// An output file that a failed run never destroys. Text is written to a temporary file beside
// the target and renamed over it by commit(), so the target holds either its old contents or
// the whole new file, never a part; dropped without commit() (an error, a crash), the
// temporary file goes and the target is untouched. A target that exists and is not a regular
// file (a device such as /dev/stdout or /dev/full, a pipe) is written directly. Every write,
// the final flush, the sync and the close are checked.
//
// A recording needs the opposite promise: what was handed over stays even if the process is
// killed a moment later. OutputMode::Streaming writes a new file in place; each flush() hands
// the text written since the last one to the operating system in whole (a crash or SIGKILL
// leaves every flushed row and no part of an unflushed one), and a flush that fails part-way
// (a full disk) cuts the file back to what the last good flush left.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "docksight/status.hpp"

namespace docksight::core {

enum class OutputMode {
  WholeAtEnd = 1,  // a temporary file renamed over the target by commit()
  Streaming,       // a new file (never an existing one) written in place, flush by flush
};

class OutputFile final {
 public:
  static Result<std::unique_ptr<OutputFile>> create(const std::string& path,
                                                    OutputMode mode = OutputMode::WholeAtEnd);
  ~OutputFile();  // without commit(): the temporary file is removed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  Status write(std::string_view text);
  // Hands what was written to the operating system (WholeAtEnd: still not at the target's
  // name; Streaming: in the file, for good).
  Status flush();
  // Flush, sync, close, and (WholeAtEnd) rename over the target. Once only; writes after it
  // are errors.
  Status commit();
  // Bytes in the file for good (Streaming: the sum of successful flushes).
  std::uint64_t bytesFlushed() const { return bytes_flushed_; }

  const std::string& path() const { return path_; }

 private:
  OutputFile() = default;
  void discard();
  Status flushStreaming();

  std::string path_;       // the target
  std::string temporary_;  // empty when writing the target directly
  std::FILE* file_ = nullptr;  // WholeAtEnd
  int fd_ = -1;                // Streaming
  std::string pending_;        // Streaming: written, not yet flushed
  std::uint64_t bytes_flushed_ = 0;
  bool failed_ = false;
};

// True when `a` and `b` name the same existing file, or the same path once made absolute.
bool sameFile(const std::string& a, const std::string& b);

}  // namespace docksight::core
