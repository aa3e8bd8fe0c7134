#pragma once
// The batch script of a study run as a Slurm job array: array task I of N runs
// `docksight-cli study --plan PLAN --out DIR --shard I/N`, so the tasks split the plan's trials
// between them and write into the same study directory, which `study --merge DIR` then reads.
#include <optional>
#include <string>
#include <vector>

#include "docksight/status.hpp"

namespace docksight::cli {

struct SlurmStudyScript final {
  std::string job_name;
  std::string docksight_cli;     // absolute path of the binary every task runs
  std::string plugin_directory;  // absolute: where that binary loads its plugins from
  std::string plan_path;         // absolute
  std::string out_directory;     // absolute: the study directory all tasks share
  std::string log_directory;     // absolute: one stdout and one stderr file per task
  int shards = 1;                // N: array tasks 0 .. N-1
  std::optional<int> array_max;  // K: at most K tasks running at once
  std::optional<std::string> partition;
  int cpus_per_task = 1;
  // Further `study` options every task gets (after --plan, --out and --shard).
  std::vector<std::string> task_arguments;
};

// The script's text, or why these paths or numbers cannot go into one (Slurm reads #SBATCH
// lines without shell quoting, so their paths may hold no blank, quote or '%').
core::Result<std::string> slurmStudyScriptText(const SlurmStudyScript& script);

// Single-quoted for bash, whatever the text holds.
std::string shellQuoted(const std::string& text);

}  // namespace docksight::cli
