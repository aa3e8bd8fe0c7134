// docksight-cli study: docking studies at scale. A plan (JSON) describes many closed-loop runs
// of the simulator through the pipeline; each trial's summary is kept in the study directory;
// --merge turns them into an error model of the tracker (README "Docking studies").
#include <cstdio>

#include <QCommandLineParser>
#include <QJsonDocument>

#include "commands.hpp"
#include "docksight/plugin_registry.hpp"
#include "docksight/study/study_directory.hpp"
#include "docksight/study/study_merge.hpp"
#include "docksight/study/study_trial.hpp"
#include "study_local_runner.hpp"
#include "study_options.hpp"
#include "study_progress.hpp"
#include "study_slurm.hpp"

namespace docksight::cli {

namespace {

int listTrials(const core::StudyPlan& plan, bool seeds_only) {
  for (const core::StudyTrial& trial : plan.trials) {
    QJsonObject line = trial.toJson();
    if (seeds_only) line.remove("settings");
    std::printf("%s\n", QJsonDocument(line).toJson(QJsonDocument::Compact).constData());
  }
  return 0;
}

// The trials of a shard (or the one trial asked for), one after another in this process.
int runInProcess(const core::StudyPlan& plan, const StudyOptions& options) {
  std::vector<const core::StudyTrial*> trials;
  if (options.action == StudyAction::RunTrial) {
    const core::StudyTrial* trial = plan.findTrial(options.trial);
    if (!trial) {
      std::fprintf(stderr, "study: %s has no trial '%s' (see study --list)\n", plan.source_path.c_str(),
                   options.trial.c_str());
      return 2;
    }
    trials.push_back(trial);
  } else {
    for (const core::StudyTrial& trial : plan.trials)
      if (options.shard.holds(trial.index)) trials.push_back(&trial);
  }
  std::size_t done_before = 0;
  for (const core::StudyTrial* trial : trials) done_before += core::trialDone(options.out_directory, *trial);
  const bool report = options.action == StudyAction::RunShard;
  StudyProgress progress(trials.size(), done_before);
  if (report) {
    std::fprintf(stderr, "study: %s: shard %d/%d, %zu of %zu trials\n", plan.name.c_str(), options.shard.index,
                 options.shard.count, trials.size(), plan.trials.size());
    progress.print();
  }
  auto registry = core::loadInstalledPlugins();
  for (const core::StudyTrial* trial : trials) {
    if (core::trialDone(options.out_directory, *trial)) continue;
    const core::Status status =
        core::runStudyTrialInto(*registry, plan, *trial, options.out_directory, options.keep_frames);
    if (!status) {
      progress.finish();
      std::fprintf(stderr, "study: %s\n", status.message().c_str());
    }
    progress.trialFinished(static_cast<bool>(status));
    if (report) progress.print();
  }
  if (report) progress.finish();
  return progress.failed() > 0 ? 1 : 0;
}

}  // namespace

int runStudyCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Docking studies: many closed-loop simulator runs through the pipeline, and the tracker's error model.\n"
      "  docksight-cli study --plan plan.json --out DIR [--workers N] [--keep-frames]\n"
      "  docksight-cli study --plan plan.json --out DIR --shard I/N      (trials with index % N == I, here)\n"
      "  docksight-cli study --plan plan.json --list [--seeds-only]      (the trial list as JSON lines)\n"
      "  docksight-cli study --merge DIR\n"
      "  docksight-cli study --plan plan.json --out DIR --slurm [--partition P] [--array-max K] [--shards N] [--wait]\n"
      "                                                              (a Slurm job array of --shard tasks)\n"
      "A re-run skips trials that have a summary.json and runs the others from scratch.");
  parser.addHelpOption();
  addStudyOptions(parser);
  addSlurmStudyOptions(parser);
  parser.process(arguments);
  auto options = studyOptionsFrom(parser);
  if (!options) {
    std::fprintf(stderr, "study: %s\n", options.error().c_str());
    return 2;
  }
  auto slurm = slurmStudyOptionsFrom(parser);
  if (!slurm) {
    std::fprintf(stderr, "study: %s\n", slurm.error().c_str());
    return 2;
  }
  if (slurm->submit && (options->action != StudyAction::RunLocally || parser.isSet("workers"))) {
    std::fprintf(stderr,
                 "study: --slurm runs the whole plan as array tasks of --shard I/N each: it goes with --plan and "
                 "--out, not with --shard, --trial, --list, --merge or --workers (--shards sets the number of tasks)\n");
    return 2;
  }
  if (options->action == StudyAction::Merge) {
    auto merged = core::mergeStudyDirectory(options->merge_directory);
    if (!merged) {
      std::fprintf(stderr, "study: %s\n", merged.error().c_str());
      return 1;
    }
    for (const std::string& warning : merged->warnings) std::fprintf(stderr, "study: %s\n", warning.c_str());
    std::printf("study: merged %zu trials into %zu cells: %s\n", merged->trials_merged, merged->cells,
                merged->written.c_str());
    return 0;
  }
  auto plan = core::loadStudyPlan(options->plan_path);
  if (!plan) {
    std::fprintf(stderr, "study: %s\n", plan.error().c_str());
    return 2;
  }
  if (options->action == StudyAction::List) return listTrials(plan.value(), options->seeds_only);
  if (auto s = core::prepareStudyDirectory(options->out_directory, plan.value()); !s) {
    std::fprintf(stderr, "study: %s\n", s.message().c_str());
    return 2;
  }
  if (slurm->submit) {
    SlurmStudySubmission submission{plan->name, options->plan_path, options->out_directory, plan->trials.size(), {}};
    if (options->keep_frames) submission.task_arguments.push_back("--keep-frames");
    return submitSlurmStudy(slurm.value(), submission);
  }
  if (options->action == StudyAction::RunLocally)
    return runStudyLocally(plan.value(), LocalRunRequest{options->plan_path, options->out_directory, options->workers,
                                                         options->keep_frames});
  return runInProcess(plan.value(), options.value());
}

}  // namespace docksight::cli
