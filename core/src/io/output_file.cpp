#include "docksight/io/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

std::string systemError() { return std::strerror(errno); }

// The permissions a new file gets from the process's umask.
mode_t newFileMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return static_cast<mode_t>(0666 & ~mask);
}

}  // namespace

Result<std::unique_ptr<OutputFile>> OutputFile::create(const std::string& path, OutputMode mode) {
  if (path.empty()) return Status::error("an output file needs a name");
  std::unique_ptr<OutputFile> output(new OutputFile());
  output->path_ = path;
  if (mode == OutputMode::Streaming) {
    // A new file only: a streamed file is the record of what happened, never written over.
    output->fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, newFileMode());
    if (output->fd_ < 0)
      return Status::error(path + (errno == EEXIST ? ": exists already; a streamed file is never overwritten"
                                                   : ": cannot create: " + systemError()));
    return output;
  }
  struct stat target {};
  const bool exists = ::stat(path.c_str(), &target) == 0;
  if (!exists && errno != ENOENT) return Status::error(path + ": cannot write: " + systemError());
  if (exists && S_ISDIR(target.st_mode)) return Status::error(path + ": is a directory");
  if (exists && !S_ISREG(target.st_mode)) {
    output->file_ = std::fopen(path.c_str(), "w");
    if (!output->file_) return Status::error(path + ": cannot write: " + systemError());
    return output;
  }
  const fs::path target_path(path);
  const fs::path directory = target_path.has_parent_path() ? target_path.parent_path() : fs::path(".");
  std::string pattern = (directory / ("." + target_path.filename().string() + ".partial-XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return Status::error(path + ": cannot create a file beside it: " + systemError());
  // Permissions as a new file would have them, or the replaced file's.
  if (::fchmod(fd, exists ? (target.st_mode & 07777) : newFileMode()) != 0) {
    const std::string why = systemError();
    ::close(fd);
    ::unlink(pattern.c_str());
    return Status::error(path + ": cannot set permissions: " + why);
  }
  output->file_ = ::fdopen(fd, "w");
  if (!output->file_) {
    const std::string why = systemError();
    ::close(fd);
    ::unlink(pattern.c_str());
    return Status::error(path + ": cannot write: " + why);
  }
  output->temporary_ = pattern;
  return output;
}

OutputFile::~OutputFile() { discard(); }

void OutputFile::discard() {
  // A streamed file keeps what its flushes handed over; only the unflushed text goes.
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  pending_.clear();
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

Status OutputFile::write(std::string_view text) {
  if (!file_ && fd_ < 0) return Status::error(path_ + ": already closed");
  if (failed_) return Status::error(path_ + ": an earlier write failed");
  if (fd_ >= 0) {
    pending_.append(text);
    return Status::ok();
  }
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    failed_ = true;
    return Status::error(path_ + ": write failed: " + systemError());
  }
  bytes_flushed_ += text.size();
  return Status::ok();
}

Status OutputFile::flushStreaming() {
  std::size_t done = 0;
  while (done < pending_.size()) {
    const ssize_t n = ::write(fd_, pending_.data() + done, pending_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? systemError() : std::string("no space written");
      failed_ = true;
      // No row may be left half there: back to what the last good flush left.
      if (done > 0 && ::ftruncate(fd_, static_cast<off_t>(bytes_flushed_)) != 0)
        return Status::error(path_ + ": write failed (" + why + ") and the partial write could not be removed: " +
                             systemError());
      return Status::error(path_ + ": write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  bytes_flushed_ += pending_.size();
  pending_.clear();
  return Status::ok();
}

Status OutputFile::flush() {
  if (fd_ >= 0) {
    if (failed_) return Status::error(path_ + ": an earlier write failed");
    return flushStreaming();
  }
  if (!file_) return Status::error(path_ + ": already closed");
  if (failed_ || std::fflush(file_) != 0 || std::ferror(file_)) {
    failed_ = true;
    return Status::error(path_ + ": write failed: " + systemError());
  }
  return Status::ok();
}

Status OutputFile::commit() {
  if (auto s = flush(); !s) {
    discard();
    return s;
  }
  if (fd_ >= 0) {
    const bool synced = ::fsync(fd_) == 0;
    const std::string why = synced ? std::string() : systemError();
    const bool closed = ::close(fd_) == 0;
    fd_ = -1;
    if (!synced) return Status::error(path_ + ": cannot sync: " + why);
    if (!closed) return Status::error(path_ + ": close failed: " + systemError());
    return Status::ok();
  }
  // A regular file is synced so that the renamed file is whole after a power cut too.
  if (!temporary_.empty() && ::fsync(::fileno(file_)) != 0) {
    const std::string why = systemError();
    discard();
    return Status::error(path_ + ": cannot sync: " + why);
  }
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) {
    const std::string why = systemError();
    discard();
    return Status::error(path_ + ": close failed: " + why);
  }
  if (!temporary_.empty()) {
    if (::rename(temporary_.c_str(), path_.c_str()) != 0) {
      const std::string why = systemError();
      discard();
      return Status::error(path_ + ": cannot replace the file: " + why);
    }
    temporary_.clear();
  }
  return Status::ok();
}

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::equivalent(a, b, error) && !error) return true;
  const fs::path absolute_a = fs::absolute(a, error);
  if (error) return false;
  const fs::path absolute_b = fs::absolute(b, error);
  if (error) return false;
  return absolute_a.lexically_normal() == absolute_b.lexically_normal();
}

}  // namespace docksight::core
