#pragma once
// The study's progress line on stderr: trials done of the total, the rate of this run, the
// time left at that rate, failures. On a terminal it rewrites one line; otherwise (a log file,
// a batch job's output) it writes a line per finished trial.
#include <chrono>
#include <cstddef>
#include <string>

namespace docksight::cli {

class StudyProgress final {
 public:
  // `total` trials to account for, of which `already_done` have a summary from an earlier run.
  StudyProgress(std::size_t total, std::size_t already_done);

  void trialFinished(bool succeeded);
  // "study: 17/200 trials done (5 before this run), 9.6 per minute, about 19 min left, 1 failed"
  std::string line() const;
  void print() const;
  // Ends the rewritten line on a terminal.
  void finish() const;

  std::size_t done() const { return done_; }
  std::size_t failed() const { return failed_; }
  double minutesElapsed() const;

 private:
  std::size_t total_;
  std::size_t before_;
  std::size_t done_;
  std::size_t failed_ = 0;
  std::chrono::steady_clock::time_point started_;
  bool terminal_;
};

}  // namespace docksight::cli
