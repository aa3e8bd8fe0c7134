// docksight-cli eval: the pipeline on a sequence with truth.csv, scored against the truth as
// the report scores its barge trials (Table 1, Figures 41-44).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "commands.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/parameter_owners.hpp"
#include "docksight/pose/pose_consistency.hpp"
#include "docksight/pose/pose_error_statistics.hpp"
#include "docksight/stop_signals.hpp"
#include "pipeline_setup.hpp"

namespace docksight::cli {

namespace {

// Detection scoring against the true LED pixels: a visible LED counts as found when a reported
// detection lies within the match radius; a reported detection far from every visible LED is
// a false one; an identified detection is right when it lies nearest the LED it was named.
struct DetectionScore {
  std::size_t visible_leds = 0;
  std::size_t found_any = 0;        // by any fused detection
  std::size_t found_reported = 0;   // by a detection that reached identification
  std::size_t reported = 0;
  std::size_t false_reported = 0;
  std::size_t identified = 0;
  std::size_t identified_right = 0;
  std::size_t frames = 0;
  // Frames by how their identification went: every identity right, some wrong yet the pose
  // reported valid (what a controller must never get), flagged ambiguous, none at all.
  std::size_t frames_all_right = 0;
  std::size_t frames_wrong_valid = 0;
  std::size_t frames_wrong_invalid = 0;
  std::size_t fused = 0;       // fused detections
  std::size_t not_at_led = 0;  // of those, near no visible LED
  std::size_t frames_ambiguous = 0;
  std::size_t frames_unidentified = 0;
  // The same outcomes by how many LEDs the frame shows (truth): 3, and 4 or more, the rows of
  // the identification goals.
  struct Outcomes final {
    std::size_t frames = 0, all_right = 0, wrong_valid = 0, wrong_invalid = 0, ambiguous = 0, unidentified = 0;
  };
  Outcomes three_visible, four_or_more_visible;
  // Flash codes: the frame (count from the first) the LEDs came into view and the first frame
  // a code named one.
  std::optional<std::size_t> first_visible_frame;
  std::optional<std::size_t> first_flash_lock_frame;

  void add(const core::FrameResult& result, double radius_px) {
    if (!result.frame || !result.frame->truth) return;
    ++frames;
    const auto& truth = *result.frame->truth;
    std::vector<bool> reported_flag(result.detections.size(), false);
    for (const auto& identity : result.identities)
      if (identity.detection_index < reported_flag.size()) reported_flag[identity.detection_index] = true;
    const auto near = [&](const core::Detection& d, const core::LedTruth& led) {
      return std::hypot(d.centroid_px.x - led.pixel.x(), d.centroid_px.y - led.pixel.y()) <= radius_px;
    };
    for (const auto& led : truth.leds) {
      if (!led.visible) continue;
      ++visible_leds;
      bool any = false, rep = false;
      for (std::size_t i = 0; i < result.detections.size(); ++i) {
        if (!near(result.detections[i], led)) continue;
        any = true;
        rep = rep || reported_flag[i];
      }
      found_any += any;
      found_reported += rep;
    }
    for (const auto& detection : result.detections) {
      ++fused;
      bool at_led = false;
      for (const auto& led : truth.leds) at_led = at_led || (led.visible && near(detection, led));
      not_at_led += !at_led;
    }
    for (std::size_t i = 0; i < result.detections.size(); ++i) {
      if (!reported_flag[i]) continue;
      ++reported;
      bool near_any = false;
      for (const auto& led : truth.leds) near_any = near_any || (led.visible && near(result.detections[i], led));
      false_reported += !near_any;
    }
    std::size_t right_here = 0;
    bool ambiguous = result.measurement && result.measurement->ambiguous;
    for (const auto& identity : result.identities) {
      ambiguous = ambiguous || identity.ambiguous;
      if (identity.led_index >= truth.leds.size() || identity.detection_index >= result.detections.size()) continue;
      ++identified;
      const bool right = near(result.detections[identity.detection_index], truth.leds[identity.led_index]);
      identified_right += right;
      right_here += right;
    }
    const bool any_visible = std::any_of(truth.leds.begin(), truth.leds.end(), [](const core::LedTruth& led) { return led.visible; });
    if (any_visible && !first_visible_frame) first_visible_frame = frames - 1;
    const bool flash_named = std::any_of(result.identities.begin(), result.identities.end(),
                                         [](const core::LedIdentity& identity) { return identity.method == "flash code"; });
    if (flash_named && !first_flash_lock_frame) first_flash_lock_frame = frames - 1;
    const std::size_t visible_here = static_cast<std::size_t>(
        std::count_if(truth.leds.begin(), truth.leds.end(), [](const core::LedTruth& led) { return led.visible; }));
    Outcomes* by_visible = visible_here >= 4 ? &four_or_more_visible : visible_here == 3 ? &three_visible : nullptr;
    if (by_visible) ++by_visible->frames;
    const auto tally = [&](std::size_t& overall, std::size_t Outcomes::*member) {
      ++overall;
      if (by_visible) ++(by_visible->*member);
    };
    if (result.identities.empty()) tally(frames_unidentified, &Outcomes::unidentified);
    else if (ambiguous) tally(frames_ambiguous, &Outcomes::ambiguous);
    else if (right_here == result.identities.size()) tally(frames_all_right, &Outcomes::all_right);
    else if (result.measurement && result.measurement->valid) tally(frames_wrong_valid, &Outcomes::wrong_valid);
    else tally(frames_wrong_invalid, &Outcomes::wrong_invalid);
  }

  static QJsonObject outcomesJson(const Outcomes& o) {
    return QJsonObject{{"frames", static_cast<qint64>(o.frames)},
                       {"all_identities_right", ratio(o.all_right, o.frames)},
                       {"wrong_identity_valid_pose", ratio(o.wrong_valid, o.frames)},
                       {"wrong_identity_invalid_pose", ratio(o.wrong_invalid, o.frames)},
                       {"ambiguous", ratio(o.ambiguous, o.frames)},
                       {"unidentified", ratio(o.unidentified, o.frames)}};
  }

  static double ratio(std::size_t a, std::size_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }

  // Frames from the LEDs coming into view to the first flash-code identity; empty without one.
  std::optional<std::size_t> framesToFirstFlashLock() const {
    if (!first_flash_lock_frame) return std::nullopt;
    return *first_flash_lock_frame - std::min(*first_flash_lock_frame, first_visible_frame.value_or(0));
  }

  QJsonObject toJson() const {
    QJsonObject json = baseJson();
    if (const auto lock = framesToFirstFlashLock()) json.insert("frames_to_first_flash_lock", static_cast<qint64>(*lock));
    json.insert("frames_by_visible_leds",
                QJsonObject{{"3", outcomesJson(three_visible)}, {"4+", outcomesJson(four_or_more_visible)}});
    return json;
  }

  QJsonObject baseJson() const {
    return QJsonObject{{"frames", static_cast<qint64>(frames)},
                       {"visible_leds", static_cast<qint64>(visible_leds)},
                       {"recall_any_detection", ratio(found_any, visible_leds)},
                       {"recall_reported", ratio(found_reported, visible_leds)},
                       {"fused_detections", static_cast<qint64>(fused)},
                       {"non_led_share", ratio(not_at_led, fused)},
                       {"false_reported_per_frame", frames ? static_cast<double>(false_reported) / frames : 0.0},
                       {"identification_accuracy", ratio(identified_right, identified)},
                       {"frames_all_identities_right", ratio(frames_all_right, frames)},
                       {"frames_wrong_identity_valid_pose", ratio(frames_wrong_valid, frames)},
                       {"frames_wrong_identity_invalid_pose", ratio(frames_wrong_invalid, frames)},
                       {"frames_ambiguous", ratio(frames_ambiguous, frames)},
                       {"frames_unidentified", ratio(frames_unidentified, frames)}};
  }
};

// The filter's pose of a frame in the solver's terms, for the same scoring: valid as the
// filter says, its covariance (Euler form), the frame's LED count and ambiguity.
core::PoseSolution filteredSolution(const core::FrameResult& result) {
  core::PoseSolution solution;
  const core::PoseEstimate& estimate = *result.estimate;
  solution.valid = estimate.valid;
  solution.pose = estimate.pose;
  solution.covariance = estimate.covariance;
  if (result.measurement) {
    solution.n_leds = result.measurement->n_leds;
    solution.ambiguous = result.measurement->ambiguous;
  }
  return solution;
}

// `solver_figures`: the solver's iterations too (a filter's pose has none).
void printTable(const core::PoseErrorStatistics& statistics, bool solver_figures = true) {
  const char* rows[] = {"range (% of range)", "bearing (deg)", "elevation (deg)", "roll (deg)", "pitch (deg)",
                        "yaw (deg)"};
  std::printf("\nTable 1: standard deviation of error (DockSight | report)\n");
  std::printf("%-20s %18s %18s %18s\n", "", "3 or more LEDs", "4 or more", "5 LEDs");
  core::PoseErrorSummary summaries[3] = {statistics.summary(3), statistics.summary(4), statistics.summary(5)};
  std::printf("%-20s %18zu %18zu %18zu\n", "poses", summaries[0].count, summaries[1].count, summaries[2].count);
  for (std::size_t c = 0; c < core::kPoseErrorComponents; ++c) {
    std::printf("%-20s", rows[c]);
    for (int column = 0; column < 3; ++column) {
      const double ours = summaries[column].count > 1 ? summaries[column].std_dev[c] : std::nan("");
      std::printf("   %7.3f | %6.2f", ours, core::PoseErrorStatistics::reportStdDev(column + 3)[c]);
    }
    std::printf("\n");
  }
  std::printf("\nMean error (3 or more LEDs):");
  for (std::size_t c = 0; c < core::kPoseErrorComponents; ++c)
    std::printf(" %s %.3f", core::toString(static_cast<core::PoseErrorComponent>(c + 1)).c_str(), summaries[0].mean[c]);
  std::printf("; mean position error %.3f m\n", summaries[0].mean_position_error_m);

  const auto print_bins = [](const char* title, const char* unit, const std::vector<core::PoseErrorBin>& bins) {
    std::printf("\n%s\n%-14s %6s %10s %10s %10s %10s %10s %10s %10s\n", title, unit, "n", "range%", "bearing",
                "elevation", "roll", "pitch", "yaw", "pos err m");
    for (const auto& bin : bins) {
      if (bin.summary.count == 0) continue;
      std::printf("%5.1f-%-8.1f %6zu", bin.low, bin.high, bin.summary.count);
      for (std::size_t c = 0; c < core::kPoseErrorComponents; ++c)
        std::printf(" %10.3f", bin.summary.count > 1 ? bin.summary.std_dev[c] : std::nan(""));
      std::printf(" %10.3f\n", bin.summary.mean_position_error_m);
    }
  };
  print_bins("Standard deviation of error against true range (Figures 41-42), 3+ LEDs", "range m",
             statistics.byRange(3));
  print_bins("Standard deviation of error against yaw off nose-on (Figures 43-44), 3+ LEDs", "yaw deg",
             statistics.byYaw(3));
  if (solver_figures) {
    const core::IterationStatistics it = statistics.iterations();
    std::printf("\nSolver iterations: %zu solves, mean %.2f; plain Newton %zu (mean %.2f), restricted step %zu "
                "(mean %.2f), at most %d. Report: plain 3.3, modified 5.4, at most 9.\n",
                it.solves, it.mean_iterations, it.plain_solves, it.plain_mean_iterations, it.restricted_solves,
                it.restricted_mean_iterations, it.max_iterations);
  }
  std::printf("Frames: %zu, no pose: %zu, homing only: %zu, ambiguous: %zu\n", statistics.frames(),
              statistics.invalidCount(), statistics.homingCount(), statistics.ambiguousCount());
}

// Whether the solver's covariance describes its errors (ALGORITHMS section 6; issue: an honest
// error budget): NEES against its 95 % chi-square band, per LED-count group.
void printConsistency(const core::PoseConsistency& consistency) {
  std::printf("\nPose covariance consistency (NEES, 6 degrees of freedom; honest: mean inside the band, median "
              "5.35, 0.05 above the 95 %% point)\n");
  std::printf("%-12s %8s %10s %22s %8s %10s %14s\n", "", "poses", "mean", "95 % band of the mean", "inside",
              "median", "above 95 % pt");
  for (int min_leds : {3, 4, 5}) {
    const core::NeesSummary s = consistency.summary(min_leds);
    if (s.count == 0) continue;
    std::printf("%d%-11s %8zu %10.3f %10.3f - %-9.3f %8s %10.3f %14.3f\n", min_leds, min_leds < 5 ? "+ LEDs" : " LEDs",
                s.count, s.mean, s.band_low, s.band_high, s.inside() ? "yes" : "no", s.median, s.fraction_above_95);
  }
}

}  // namespace

int runEvalCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Run the pipeline on a sequence directory with truth.csv and score it as the report's Table 1.\n"
      "Frames are evaluated on their own (pipeline mode single_frame, as process --single-frame) unless --tracking\n"
      "is given.");
  parser.addHelpOption();
  addPipelineRunOptions(parser);
  parser.addOption({"json", "Write the figures as JSON to this file.", "file"});
  parser.addOption({"tracking", "Run the tracker as live (only confirmed tracks are identified)."});
  parser.addOption({"match-radius-px", "Detection-to-truth match radius for recall.", "px", "3"});
  parser.process(arguments);
  if (!parser.isSet("input")) {
    std::fprintf(stderr, "eval: --input DIR (a sequence directory with truth.csv) is required\n");
    return 2;
  }
  if (parser.isSet("tracking") && parser.isSet("single-frame")) {
    std::fprintf(stderr, "eval: --tracking and --single-frame exclude each other\n");
    return 2;
  }
  bool radius_ok = false;
  const double radius_px = parser.value("match-radius-px").toDouble(&radius_ok);
  if (!radius_ok || !(radius_px > 0.0) || !std::isfinite(radius_px)) {
    std::fprintf(stderr, "eval: --match-radius-px must be a positive number\n");
    return 2;
  }
  const auto limit = frameLimit(parser);
  if (!limit) {
    std::fprintf(stderr, "eval: %s\n", limit.error().c_str());
    return 2;
  }
  // Single frame unless asked to track, or unless the configuration chose the mode itself.
  auto setup = setUpPipeline(parser, [&parser](core::Configuration& configuration) {
    QJsonObject& pipeline = configuration.parameters[std::string(core::kPipelineOwner)];
    if (!parser.isSet("tracking") && !pipeline.contains("mode")) pipeline.insert("mode", "single_frame");
  });
  if (!setup.session) {
    std::fprintf(stderr, "eval: %s\n", setup.error.c_str());
    return setup.exit_code;
  }
  core::Pipeline& pipeline = *setup.session->pipeline;
  if (!pipeline.sourceCapabilities().ground_truth) {
    std::fprintf(stderr, "eval: %s has no truth.csv\n", qPrintable(parser.value("input")));
    return 1;
  }
  if (auto s = pipeline.start(); !s) {
    std::fprintf(stderr, "eval: %s\n", s.message().c_str());
    return 1;
  }
  core::PoseErrorStatistics statistics;
  core::PoseConsistency consistency;
  // The filter's pose, scored the same way, when a filter runs.
  core::PoseErrorStatistics filtered_statistics;
  core::PoseConsistency filtered_consistency;
  DetectionScore detection;
  long long processed = 0;
  const auto started = std::chrono::steady_clock::now();
  core::installStopSignals();  // a stop scores the frames processed so far
  while ((limit.value() == 0 || processed < limit.value()) && !core::stopRequested()) {
    auto result = pipeline.step();
    if (!result) {
      if (result.status().code() == core::StatusCode::EndOfStream) break;
      std::fprintf(stderr, "eval: %s\n", result.error().c_str());
      return 1;
    }
    if (!result->frame_problem.empty()) {
      std::fprintf(stderr, "eval: frame %llu: %s\n", static_cast<unsigned long long>(result->sequence),
                   result->frame_problem.c_str());
      return 1;
    }
    if (!result->frame) continue;  // no frame in time: nothing to score
    ++processed;
    if (!result->frame->truth) continue;
    statistics.add(result->frame->truth->pose, result->measurement.value_or(core::PoseSolution{}));
    consistency.add(result->frame->truth->pose, result->measurement.value_or(core::PoseSolution{}));
    detection.add(result.value(), radius_px);
    if (result->estimate) {
      const core::PoseSolution solution = filteredSolution(result.value());
      filtered_statistics.add(result->frame->truth->pose, solution);
      filtered_consistency.add(result->frame->truth->pose, solution);
    }
  }
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  pipeline.stop();
  const double fps = elapsed_s > 0.0 ? static_cast<double>(processed) / elapsed_s : 0.0;

  std::printf("eval: %lld frames of %s, solver %s, %s\n", processed, qPrintable(parser.value("input")),
              pipeline.solverId().c_str(),
              pipeline.mode() == core::PipelineMode::SingleFrame ? "single frame" : "tracking");
  printTable(statistics);
  printConsistency(consistency);
  const bool filtered = filtered_statistics.frames() > 0;  // a filter ran
  if (filtered) {
    std::printf("\nThe filter's pose (the same frames; LED counts are the frame's measurement's)\n");
    printTable(filtered_statistics, false);
    printConsistency(filtered_consistency);
    std::printf("\n");
  }
  const QJsonObject detection_json = detection.toJson();
  std::printf("Detection: recall %.3f (any fused detection), %.3f (identified); false reported per frame %.3f; "
              "identification accuracy %.3f\n",
              detection_json.value("recall_any_detection").toDouble(), detection_json.value("recall_reported").toDouble(),
              detection_json.value("false_reported_per_frame").toDouble(),
              detection_json.value("identification_accuracy").toDouble());
  std::printf("Detections: %lld fused, share near no visible LED %.3f\n",
              static_cast<long long>(detection_json.value("fused_detections").toInteger()),
              detection_json.value("non_led_share").toDouble());
  std::printf("Identification by frame: all right %.4f, a wrong identity with a valid pose %.4f, with no valid pose "
              "%.4f, ambiguous %.4f, unidentified %.4f\n",
              detection_json.value("frames_all_identities_right").toDouble(),
              detection_json.value("frames_wrong_identity_valid_pose").toDouble(),
              detection_json.value("frames_wrong_identity_invalid_pose").toDouble(),
              detection_json.value("frames_ambiguous").toDouble(),
              detection_json.value("frames_unidentified").toDouble());
  const QJsonObject by_visible = detection_json.value("frames_by_visible_leds").toObject();
  for (const char* row : {"4+", "3"}) {
    const QJsonObject o = by_visible.value(row).toObject();
    std::printf("  with %s LEDs visible (%lld frames): all right %.4f, wrong with a valid pose %.4f, with no valid pose "
                "%.4f, ambiguous %.4f, unidentified %.4f\n",
                row, static_cast<long long>(o.value("frames").toInteger()), o.value("all_identities_right").toDouble(),
                o.value("wrong_identity_valid_pose").toDouble(), o.value("wrong_identity_invalid_pose").toDouble(),
                o.value("ambiguous").toDouble(), o.value("unidentified").toDouble());
  }
  if (const auto lock = detection.framesToFirstFlashLock())
    std::printf("Flash codes: first LED named by its code %zu frames after the LEDs came into view\n", *lock);
  std::printf("Speed: %.1f frames per second (whole pipeline including PNG decoding, one thread)\n", fps);

  if (parser.isSet("json")) {
    QJsonObject json = statistics.toJson();
    json.insert("detection", detection_json);
    json.insert("nees", consistency.toJson());
    if (filtered) {
      QJsonObject filtered_json = filtered_statistics.toJson();
      filtered_json.insert("nees", filtered_consistency.toJson());
      json.insert("filtered", filtered_json);
    }
    json.insert("frames_per_second", fps);
    json.insert("solver", QString::fromStdString(pipeline.solverId()));
    json.insert("input", parser.value("input"));
    if (auto s = core::writeJsonAtomically(parser.value("json").toStdString(), json); !s) {
      std::fprintf(stderr, "eval: %s\n", s.message().c_str());
      return 1;
    }
  }
  if (core::stopRequested()) {
    std::fprintf(stderr, "eval: stopped by a signal after %lld frames; the figures are theirs\n", processed);
    return core::stopExitCode();
  }
  return 0;
}

}  // namespace docksight::cli
