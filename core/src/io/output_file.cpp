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

Result<std::unique_ptr<OutputFile>> OutputFile::create(const std::string& path) {
  if (path.empty()) return Status::error("an output file needs a name");
  std::unique_ptr<OutputFile> output(new OutputFile());
  output->path_ = path;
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
  if (file_) std::fclose(file_);
  file_ = nullptr;
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
}

Status OutputFile::write(std::string_view text) {
  if (!file_) return Status::error(path_ + ": already closed");
  if (failed_) return Status::error(path_ + ": an earlier write failed");
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    failed_ = true;
    return Status::error(path_ + ": write failed: " + systemError());
  }
  return Status::ok();
}

Status OutputFile::flush() {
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
