#include "study_progress.hpp"

#include <cstdio>

#include <unistd.h>

namespace docksight::cli {

StudyProgress::StudyProgress(std::size_t total, std::size_t already_done)
    : total_(total), before_(already_done), done_(already_done), started_(std::chrono::steady_clock::now()),
      terminal_(isatty(STDERR_FILENO) != 0) {}

void StudyProgress::trialFinished(bool succeeded) {
  if (succeeded) ++done_;
  else ++failed_;
}

double StudyProgress::minutesElapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() / 60.0;
}

std::string StudyProgress::line() const {
  char text[256];
  const std::size_t run_here = done_ - before_;
  const double minutes = minutesElapsed();
  const double rate = minutes > 0.0 ? static_cast<double>(run_here) / minutes : 0.0;
  const std::size_t left = total_ - done_ - failed_;
  char eta[64] = "time left unknown";
  if (left == 0) std::snprintf(eta, sizeof eta, "none left");
  else if (rate > 0.0) std::snprintf(eta, sizeof eta, "about %.1f min left", static_cast<double>(left) / rate);
  int n = std::snprintf(text, sizeof text, "study: %zu/%zu trials done", done_, total_);
  if (before_ > 0) n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), " (%zu before this run)", before_);
  n += std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), ", %.1f per minute, %s", rate, eta);
  if (failed_ > 0) std::snprintf(text + n, sizeof text - static_cast<std::size_t>(n), ", %zu failed", failed_);
  return text;
}

void StudyProgress::print() const {
  if (terminal_) std::fprintf(stderr, "\r%-110s", line().c_str());
  else std::fprintf(stderr, "%s\n", line().c_str());
  std::fflush(stderr);
}

void StudyProgress::finish() const {
  if (terminal_) std::fprintf(stderr, "\n");
}

}  // namespace docksight::cli
