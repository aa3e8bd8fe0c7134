#include "study_options.hpp"

#include <QThread>

namespace docksight::cli {

void addStudyOptions(QCommandLineParser& parser) {
  parser.addOption({"plan", "The study plan (JSON; README \"Docking studies\").", "file"});
  parser.addOption({"out", "The study directory: trials/<id>/summary.json, plan.json; merge writes beside them.", "dir"});
  parser.addOption({"workers", "Worker processes of the local runner (default: the number of cores).", "n"});
  parser.addOption({"shard", "Run only the trials whose index % N == I, in this process (a cluster array task).", "I/N"});
  parser.addOption({"trial", "Run this one trial (id or index) in this process (what a worker runs).", "id"});
  parser.addOption({"keep-frames", "Keep each trial's results.csv and truth.csv in its directory."});
  parser.addOption({"list", "Print the plan's trials as JSON lines (index, id, seed, settings); run nothing."});
  parser.addOption({"seeds-only", "With --list: print each trial's index, id and seed, without its settings."});
  parser.addOption({"merge", "Merge a study directory's trials into error_model.csv/.json, coverage.csv and plots/.",
                    "dir"});
}

core::Result<StudyOptions> studyOptionsFrom(const QCommandLineParser& parser) {
  StudyOptions options;
  options.keep_frames = parser.isSet("keep-frames");
  options.seeds_only = parser.isSet("seeds-only");
  const auto refuse_with = [&parser](const char* action, std::initializer_list<const char*> others) -> core::Status {
    for (const char* other : others)
      if (parser.isSet(other)) return core::Status::error(std::string("--") + action + " and --" + other + " exclude each other");
    return core::Status::ok();
  };
  if (parser.isSet("merge")) {
    if (auto s = refuse_with("merge", {"plan", "out", "workers", "shard", "trial", "list", "keep-frames"}); !s) return s;
    options.action = StudyAction::Merge;
    options.merge_directory = parser.value("merge").toStdString();
    return options;
  }
  if (!parser.isSet("plan")) return core::Status::error("--plan plan.json is required (or --merge DIR)");
  options.plan_path = parser.value("plan").toStdString();
  if (options.seeds_only && !parser.isSet("list")) return core::Status::error("--seeds-only goes with --list");
  if (parser.isSet("list")) {
    if (auto s = refuse_with("list", {"workers", "shard", "trial", "keep-frames"}); !s) return s;
    options.action = StudyAction::List;
    return options;
  }
  if (!parser.isSet("out")) return core::Status::error("--out DIR (the study directory) is required");
  options.out_directory = parser.value("out").toStdString();
  if (parser.isSet("shard")) {
    if (auto s = refuse_with("shard", {"workers", "trial"}); !s) return s;
    auto shard = core::parseStudyShard(parser.value("shard").toStdString());
    if (!shard) return shard.status();
    options.shard = shard.value();
    options.action = StudyAction::RunShard;
    return options;
  }
  if (parser.isSet("trial")) {
    if (auto s = refuse_with("trial", {"workers"}); !s) return s;
    options.trial = parser.value("trial").toStdString();
    options.action = StudyAction::RunTrial;
    return options;
  }
  options.workers = QThread::idealThreadCount();
  if (parser.isSet("workers")) {
    bool ok = false;
    options.workers = parser.value("workers").toInt(&ok);
    if (!ok || options.workers < 1 || options.workers > 1024)
      return core::Status::error("--workers '" + parser.value("workers").toStdString() +
                                 "' must be a whole number from 1 to 1024");
  }
  options.workers = std::max(1, options.workers);
  options.action = StudyAction::RunLocally;
  return options;
}

}  // namespace docksight::cli
