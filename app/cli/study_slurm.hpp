#pragma once
// docksight-cli study --slurm: the study as a Slurm job array. Writes DIR/slurm/study.sbatch
// (see study_slurm_script.hpp), submits it with sbatch, prints the job id and how to follow
// and merge it, and with --wait blocks until every array task has left the queue.
#include <optional>
#include <string>
#include <vector>

#include <QCommandLineParser>

#include "docksight/status.hpp"

namespace docksight::cli {

struct SlurmStudyOptions final {
  bool submit = false;                  // --slurm
  std::optional<std::string> partition;  // --partition P
  std::optional<int> array_max;          // --array-max K
  std::optional<int> shards;             // --shards N (default: one task per trial, see below)
  bool wait = false;                     // --wait
};

// The options above, declared once for the study command's parser.
void addSlurmStudyOptions(QCommandLineParser& parser);
// Reads and checks them; --partition, --array-max, --shards and --wait without --slurm are refused.
core::Result<SlurmStudyOptions> slurmStudyOptionsFrom(const QCommandLineParser& parser);

// The largest job array Slurm accepts unless a site raises MaxArraySize (1001 tasks, 0..1000).
inline constexpr int kSlurmDefaultMaxArrayTasks = 1000;

struct SlurmStudySubmission final {
  std::string plan_name;       // the job's name is made from it
  std::string plan_path;       // as given; made absolute here
  std::string out_directory;   // as given, already prepared as a study directory; made absolute here
  std::size_t trial_count = 0;
  std::vector<std::string> task_arguments;  // further study options for every task
};

// Writes the script, submits it and (with --wait) waits. Returns the command's exit status:
// 0 submitted (and with --wait, every task finished), 1 sbatch missing, submission refused or a
// task failed, 2 bad options.
int submitSlurmStudy(const SlurmStudyOptions& options, const SlurmStudySubmission& submission);

}  // namespace docksight::cli
