#pragma once
// docksight-cli study's command line: which of its actions was asked for and with what. The
// options are declared and read here only, so that each way of running a study (the local
// runner, a shard, a cluster's batch job) adds its own options in one place.
#include <optional>
#include <string>

#include <QCommandLineParser>

#include "docksight/status.hpp"
#include "docksight/study/study_plan.hpp"

namespace docksight::cli {

enum class StudyAction {
  RunLocally,  // --plan --out [--workers N]: worker processes, one trial each
  RunShard,    // --plan --out --shard I/N: this process runs the shard's trials
  RunTrial,    // --plan --out --trial ID: this process runs one trial (what a worker runs)
  List,        // --plan --list: the trial list as JSON lines
  Merge,       // --merge DIR: the error model of a study directory
};

struct StudyOptions final {
  StudyAction action = StudyAction::RunLocally;
  std::string plan_path;
  std::string out_directory;
  std::string merge_directory;
  int workers = 1;
  core::StudyShard shard;
  std::string trial;  // id or index
  bool keep_frames = false;
  bool seeds_only = false;
};

void addStudyOptions(QCommandLineParser& parser);
// Checks the combination and the values; every message names the option.
core::Result<StudyOptions> studyOptionsFrom(const QCommandLineParser& parser);

}  // namespace docksight::cli
