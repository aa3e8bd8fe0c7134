// docksight-cli compare A.csv B.csv: how two results CSVs of the same frames differ (a
// recording processed with other plugins or parameters, or by another build).
// Exit status: 0 identical, 1 different, 2 bad usage or unreadable input.
#include <cstdio>
#include <string>

#include <QCommandLineParser>

#include "commands.hpp"
#include "docksight/io/results_comparison.hpp"

namespace docksight::cli {

namespace {

// "12, 13, 14 ... (40 in all)": the first few of a list of frames.
std::string someFrames(const std::vector<std::uint64_t>& frames) {
  std::string text;
  const std::size_t shown = std::min<std::size_t>(frames.size(), 8);
  for (std::size_t i = 0; i < shown; ++i) text += (i ? ", " : "") + std::to_string(frames[i]);
  if (frames.size() > shown) text += " ... (" + std::to_string(frames.size()) + " in all)";
  return text;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

void print(const core::ResultsComparison& c, const std::string& name_a, const std::string& name_b) {
  std::printf("A: %s (%zu frames)\nB: %s (%zu frames)\n", name_a.c_str(), c.frames_a, name_b.c_str(), c.frames_b);
  std::printf("frames in both: %zu\n", c.frames_common);
  if (!c.frames_only_in_a.empty()) std::printf("frames only in A: %s\n", someFrames(c.frames_only_in_a).c_str());
  if (!c.frames_only_in_b.empty()) std::printf("frames only in B: %s\n", someFrames(c.frames_only_in_b).c_str());
  if (!c.columns_only_in_a.empty()) std::printf("columns only in A: %s\n", joined(c.columns_only_in_a).c_str());
  if (!c.columns_only_in_b.empty()) std::printf("columns only in B: %s\n", joined(c.columns_only_in_b).c_str());
  std::printf("state disagreements: %zu\n", c.state_disagreements.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(c.state_disagreements.size(), 8); ++i)
    std::printf("  frame %llu: A %s, B %s\n", static_cast<unsigned long long>(c.state_disagreements[i].frame),
                c.state_disagreements[i].state_a.c_str(), c.state_disagreements[i].state_b.c_str());
  if (c.pose) {
    const core::PoseDifference& p = *c.pose;
    std::printf("pose: both valid %zu, only A %zu, only B %zu\n", p.frames_both_valid, p.frames_valid_only_in_a,
                p.frames_valid_only_in_b);
    if (p.frames_both_valid > 0)
      std::printf("pose difference: position mean %.6g m, max %.6g m (frame %llu), max %.4g %% of range; attitude max "
                  "%.6g deg\n",
                  p.mean_position_m, p.max_position_m, static_cast<unsigned long long>(p.max_position_frame),
                  p.max_position_pct_range, p.max_attitude_deg);
  }
  std::printf("columns compared: %zu, differing: %zu\n", c.columns_compared, c.differing_columns.size());
  for (const auto& d : c.differing_columns) {
    if (d.max_abs_difference)
      std::printf("  %-20s %zu rows differ, max |A-B| %.6g, first at frame %llu\n", d.column.c_str(), d.rows_differing,
                  *d.max_abs_difference, static_cast<unsigned long long>(d.first_frame));
    else
      std::printf("  %-20s %zu rows differ, first at frame %llu\n", d.column.c_str(), d.rows_differing,
                  static_cast<unsigned long long>(d.first_frame));
  }
  std::printf("%s\n", c.identical() ? "identical" : "different");
}

}  // namespace

int runCompareCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Compare two results CSVs frame by frame.\n"
      "  docksight-cli compare A.csv B.csv [--ignore COLUMN,...] [--tolerance X]\n"
      "Exit status 0 when they agree, 1 when they differ, 2 on bad usage or input.");
  parser.addHelpOption();
  parser.addPositionalArgument("a", "The first results CSV.");
  parser.addPositionalArgument("b", "The second results CSV.");
  parser.addOption({"ignore", "Columns to leave out, comma separated (default: latency_us).", "columns", "latency_us"});
  parser.addOption({"tolerance", "Numbers closer than this count as equal (default 0).", "x", "0"});
  parser.process(arguments);
  const QStringList files = parser.positionalArguments();
  if (files.size() != 2) {
    std::fprintf(stderr, "compare: give two results CSVs\n");
    return 2;
  }
  core::ComparisonOptions options;
  options.ignored_columns.clear();
  for (const QString& column : parser.value("ignore").split(',', Qt::SkipEmptyParts))
    options.ignored_columns.push_back(column.trimmed().toStdString());
  bool ok = false;
  options.tolerance = parser.value("tolerance").toDouble(&ok);
  if (!ok || !(options.tolerance >= 0.0)) {
    std::fprintf(stderr, "compare: --tolerance must be a number of 0 or more\n");
    return 2;
  }
  const std::string name_a = files[0].toStdString();
  const std::string name_b = files[1].toStdString();
  auto a = core::readCsv(name_a);
  if (!a) {
    std::fprintf(stderr, "compare: %s\n", a.error().c_str());
    return 2;
  }
  auto b = core::readCsv(name_b);
  if (!b) {
    std::fprintf(stderr, "compare: %s\n", b.error().c_str());
    return 2;
  }
  auto comparison = core::compareResults(a.value(), b.value(), options, name_a, name_b);
  if (!comparison) {
    std::fprintf(stderr, "compare: %s\n", comparison.error().c_str());
    return 2;
  }
  print(comparison.value(), name_a, name_b);
  return comparison->identical() ? 0 : 1;
}

}  // namespace docksight::cli
