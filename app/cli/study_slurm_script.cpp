#include "study_slurm_script.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace docksight::cli {

namespace {

// Slurm splits an #SBATCH line at blanks and expands '%' patterns in file names: such paths
// would silently name other files.
core::Status checkSbatchPath(const std::string& what, const std::string& path) {
  const bool unsafe = std::any_of(path.begin(), path.end(), [](char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '"' || c == '\'' || c == '%' || c == '\\';
  });
  if (unsafe)
    return core::Status::error(what + " '" + path +
                               "' holds a blank, quote, backslash or '%', which a Slurm batch script cannot name: "
                               "choose a plainer path");
  if (path.empty() || path.front() != '/') return core::Status::error(what + " '" + path + "' is not absolute");
  return core::Status::ok();
}

}  // namespace

std::string shellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

core::Result<std::string> slurmStudyScriptText(const SlurmStudyScript& script) {
  if (script.shards < 1) return core::Status::error("the number of array tasks must be at least 1");
  if (script.array_max && *script.array_max < 1)
    return core::Status::error("the number of tasks running at once must be at least 1");
  if (script.cpus_per_task < 1) return core::Status::error("each task needs at least one CPU");
  for (const auto& [what, path] : {std::pair<std::string, std::string>{"the study directory", script.out_directory},
                                   {"the log directory", script.log_directory}}) {
    if (auto status = checkSbatchPath(what, path); !status) return status;
  }
  for (const auto& [what, path] : {std::pair<std::string, std::string>{"docksight-cli", script.docksight_cli},
                                   {"the plugin directory", script.plugin_directory},
                                   {"the plan", script.plan_path}}) {
    if (path.empty() || path.front() != '/') return core::Status::error(what + " '" + path + "' is not absolute");
  }
  const bool name_unsafe = std::any_of(script.job_name.begin(), script.job_name.end(), [](char c) {
    return !(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.');
  });
  if (script.job_name.empty() || name_unsafe)
    return core::Status::error("the job name '" + script.job_name + "' must be letters, digits, '-', '_' or '.'");

  if (script.partition) {
    const std::string& partition = *script.partition;
    const bool partition_unsafe = std::any_of(partition.begin(), partition.end(), [](char c) {
      return !(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == ',');
    });
    if (partition.empty() || partition_unsafe)
      return core::Status::error("the partition '" + partition + "' must be letters, digits, '-', '_', '.' or ','");
  }

  const std::string last_task = std::to_string(script.shards - 1);
  const std::string shards = std::to_string(script.shards);
  std::string text;
  text += "#!/bin/bash\n";
  text += "# A DockSight study as a Slurm job array, written by `docksight-cli study --slurm`.\n";
  text += "# Array task I of " + shards + " runs the plan's trials whose index % " + shards +
          " is I; every task writes into the\n# same study directory; `docksight-cli study --merge` combines them. "
          "Submit it again to redo\n# what a killed task left unfinished: finished trials are skipped.\n";
  text += "#SBATCH --job-name=" + script.job_name + "\n";
  text += "#SBATCH --array=0-" + last_task + (script.array_max ? "%" + std::to_string(*script.array_max) : "") + "\n";
  text += "#SBATCH --ntasks=1\n";
  text += "#SBATCH --cpus-per-task=" + std::to_string(script.cpus_per_task) + "\n";
  if (script.partition) text += "#SBATCH --partition=" + *script.partition + "\n";
  text += "#SBATCH --chdir=" + script.out_directory + "\n";
  // %a is the array task, %A the array job: a re-submission keeps the earlier logs.
  text += "#SBATCH --output=" + script.log_directory + "/task-%a-job-%A.out\n";
  text += "#SBATCH --error=" + script.log_directory + "/task-%a-job-%A.err\n";
  text += "set -u\n";
  text += "docksight_cli=" + shellQuoted(script.docksight_cli) + "\n";
  text += "plugin_directory=" + shellQuoted(script.plugin_directory) + "\n";
  text += "plan=" + shellQuoted(script.plan_path) + "\n";
  text += "study_directory=" + shellQuoted(script.out_directory) + "\n";
  text += "# Every node must see the same files: say so plainly when one does not.\n";
  text += "for needed in \"$docksight_cli\" \"$plugin_directory\" \"$plan\" \"$study_directory\"; do\n";
  text += "  if [ ! -e \"$needed\" ]; then\n";
  text += "    echo \"docksight study task ${SLURM_ARRAY_TASK_ID:-?} on $(hostname): $needed does not exist here "
          "(is it on a file system every node mounts?)\" >&2\n";
  text += "    exit 1\n";
  text += "  fi\n";
  text += "done\n";
  text += "if [ -z \"${SLURM_ARRAY_TASK_ID:-}\" ]; then\n";
  text += "  echo \"docksight study: run this script with sbatch (SLURM_ARRAY_TASK_ID is not set)\" >&2\n";
  text += "  exit 2\n";
  text += "fi\n";
  text += "exec \"$docksight_cli\" study --plan \"$plan\" --out \"$study_directory\" --shard "
          "\"$SLURM_ARRAY_TASK_ID/" + shards + "\"";
  for (const auto& argument : script.task_arguments) text += " " + shellQuoted(argument);
  text += "\n";
  return text;
}

}  // namespace docksight::cli
