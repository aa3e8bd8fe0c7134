// Pipeline: the stages in order with recording fakes in every role. Tracking mode hands the
// previous pose to identification and the solver; single-frame mode solves each frame alone;
// parameters are routed by owner and roll back when refused; leaving Tracking resets the
// history; a schedule from a user's file is checked strictly.
#include <QtTest>

#include <cmath>
#include <numbers>

#include <QJsonDocument>

#include <QTemporaryDir>

#include "docksight/io/csv.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/pipeline/pipeline.hpp"
#include "docksight/tracking/tracker.hpp"
#include "shipped_configuration.hpp"

using namespace docksight::core;

namespace {

constexpr const char* kDetectorId = "fake-detector";
constexpr double kFramePeriodS = 0.1;

// The UUV 8 m ahead, nose-on: where the detector sees its LEDs.
Pose truePose() {
  Pose pose;
  pose.position_m = {8.0, 0.2, -0.1};
  pose.yaw_rad = std::numbers::pi;
  return pose;
}

struct Calls final {
  std::vector<ParameterSet> detector_parameters;  // every setParameters() the detector accepted
  int identify_calls = 0;
  int identify_with_prior = 0;
  int identify_with_candidates = 0;
  bool extra_identity = false;  // the identifier also returns two bad identities
  bool ambiguous_identities = false;  // the identifier flags what it names ambiguous
  int identifier_resets = 0;
  int solve_calls = 0;
  int solve_with_prior = 0;
  int filter_updates = 0;
  int filter_resets = 0;
};

// Sees every LED of the model at its projected pixel while `visible` says so. Refuses gain 7,
// a rule beyond the schema's range, so that a refused live change can be watched.
class ProjectingDetector final : public LedDetector {
 public:
  ProjectingDetector(Calls& calls, const CameraModel& camera, const UuvModel& uuv, const bool& visible)
      : calls_(calls), camera_(camera), uuv_(uuv), visible_(visible) {}

  Status setParameters(const ParameterSet& parameters) override {
    if (parameters.getDouble("gain", 1.0) == 7.0) return Status::error("fake-detector: gain 7 is not allowed");
    calls_.detector_parameters.push_back(parameters);
    return Status::ok();
  }
  Result<std::vector<Detection>> detect(const DetectorInput& input) override {
    std::vector<Detection> detections;
    if (!input.frame || !visible_) return detections;
    for (const auto& led : uuv_.leds) {
      const auto pixel = camera_.project(truePose().toCamera(led.position_m));
      if (!pixel) continue;
      Detection detection;
      detection.centroid_px = {pixel->x(), pixel->y()};
      detection.area_px = 30.0;
      detection.certainty = 1.0;
      detection.mean_intensity = detection.peak_intensity = 250.0;
      detection.bounding_box = cv::Rect(static_cast<int>(pixel->x()) - 3, static_cast<int>(pixel->y()) - 3, 6, 6);
      detections.push_back(detection);
    }
    return detections;
  }

 private:
  Calls& calls_;
  const CameraModel& camera_;
  const UuvModel& uuv_;
  const bool& visible_;
};

// Names each detection by the model LED nearest its pixel under the true pose.
class RecordingIdentifier final : public LedIdentifier {
 public:
  RecordingIdentifier(Calls& calls, const CameraModel& camera, const UuvModel& uuv)
      : calls_(calls), camera_(camera), uuv_(uuv) {}
  Status setParameters(const ParameterSet&) override { return Status::ok(); }
  Result<std::vector<LedIdentity>> identify(const IdentifierInput& input) override {
    ++calls_.identify_calls;
    if (input.prior_pose) ++calls_.identify_with_prior;
    if (!input.candidates.empty()) ++calls_.identify_with_candidates;
    std::vector<LedIdentity> identities;
    for (std::size_t d : input.candidates) {
      const cv::Point2d pixel = (*input.detections)[d].centroid_px;
      for (std::size_t l = 0; l < uuv_.leds.size(); ++l) {
        const auto expected = camera_.project(truePose().toCamera(uuv_.leds[l].position_m));
        if (expected && std::hypot(expected->x() - pixel.x, expected->y() - pixel.y) < 0.5)
          identities.push_back({d, l, 1.0, "fake", calls_.ambiguous_identities});
      }
    }
    if (calls_.extra_identity && !identities.empty()) {
      identities.push_back({identities.front().detection_index + 100, 1, 1.0, "fake", false});
      identities.push_back({identities.back().detection_index, identities.front().led_index, 1.0, "fake", false});
    }
    return identities;
  }
  void reset() override { ++calls_.identifier_resets; }

 private:
  Calls& calls_;
  const CameraModel& camera_;
  const UuvModel& uuv_;
};

class RecordingSolver final : public PoseSolver {
 public:
  explicit RecordingSolver(Calls& calls) : calls_(calls) {}
  Status setParameters(const ParameterSet&) override { return Status::ok(); }
  Result<PoseSolution> solve(const SolverInput& input) override {
    ++calls_.solve_calls;
    if (input.prior) ++calls_.solve_with_prior;
    PoseSolution solution;
    solution.valid = input.correspondences.size() >= 3;
    solution.solver_id = "fake-solver";
    solution.n_leds = static_cast<int>(input.correspondences.size());
    solution.pose = truePose();
    return solution;
  }

 private:
  Calls& calls_;
};

class CountingFilter final : public PoseFilter {
 public:
  explicit CountingFilter(Calls& calls) : calls_(calls) {}
  Status setParameters(const ParameterSet&) override { return Status::ok(); }
  PoseEstimate update(std::int64_t timestamp_ns, const std::optional<PoseSolution>& measurement) override {
    ++calls_.filter_updates;
    PoseEstimate estimate;
    estimate.timestamp_ns = timestamp_ns;
    estimate.valid = measurement && measurement->valid;
    if (estimate.valid) estimate.pose = measurement->pose;
    return estimate;
  }
  void reset() override { ++calls_.filter_resets; }

 private:
  Calls& calls_;
};

const ParameterSchema& detectorSchema() {
  static const ParameterSchema schema{ParameterSpec{.name = "gain", .type = ParameterType::Double,
                                                    .default_value = 1.0, .min = 0.0, .max = 10.0, .unit = "",
                                                    .help = "", .choices = {}}};
  return schema;
}

// A pipeline of fakes in every role but the source (frames are handed to process()).
struct Rig final {
  Calls calls;
  CameraModel camera;
  UuvModel uuv;
  bool visible = true;
  bool exposure_known = true;  // false: frames as a video file delivers them
  std::unique_ptr<Pipeline> pipeline;
  std::uint64_t next_frame = 0;

  explicit Rig(Configuration configuration, bool with_identifier = true) {
    auto camera_model = loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
    auto uuv_model = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
    if (!camera_model || !uuv_model) qFatal("pipeline test: the models do not load");
    camera = camera_model.value();
    uuv = uuv_model.value();
    PipelineComponents components;
    components.detectors.push_back(
        {kDetectorId, std::make_unique<ProjectingDetector>(calls, camera, uuv, visible), detectorSchema()});
    if (with_identifier)
      components.identifier = {"fake-identifier", std::make_unique<RecordingIdentifier>(calls, camera, uuv), {}};
    components.solver = {"fake-solver", std::make_unique<RecordingSolver>(calls), {}};
    components.filter = {"fake-filter", std::make_unique<CountingFilter>(calls), {}};
    components.camera = camera;
    components.uuv = uuv;
    auto built = Pipeline::fromComponents(std::move(components), configuration);
    if (!built) qFatal("pipeline test: %s", built.error().c_str());
    pipeline = std::move(built).value();
  }

  FrameResult step() {
    auto frame = std::make_shared<Frame>();
    frame->image = cv::Mat::zeros(camera.height_px, camera.width_px, CV_8UC1);
    frame->sequence = next_frame;
    frame->timestamp_ns = static_cast<std::int64_t>(std::llround(static_cast<double>(next_frame) * kFramePeriodS * 1e9));
    frame->exposure_us = exposure_known ? 1000.0 : 0.0;
    frame->exposure_known = exposure_known;
    ++next_frame;
    return pipeline->process(frame);
  }

  // Frames until the tracker reports Tracking (false if it never does within `max_frames`).
  bool runToTracking(int max_frames = 200) {
    for (int i = 0; i < max_frames; ++i)
      if (step().state == TrackerState::Tracking) return true;
    return false;
  }
};

Configuration configurationWith(const char* schedule_json = nullptr) {
  Configuration configuration = docksight::fixtures::shippedConfiguration();
  configuration.detectors = {kDetectorId};
  configuration.schedule = QJsonObject{};
  if (schedule_json) {
    configuration.schedule = QJsonDocument::fromJson(schedule_json).object();
    configuration.schedule_from_defaults = false;
  }
  return configuration;
}

// Without model-vouched acquisition: its cold identify-and-solve attempts before Tracking are
// the tracker's rule (tst_model_fit_acquisition); these tests count the Tracking flow's calls.
Configuration configurationWithoutModelFit() {
  Configuration configuration = configurationWith();
  configuration.parameters["tracker"]["model_fit_min_leds"] = 0;
  return configuration;
}

const char* kGainSchedule = R"({"by": "separation_px", "stages": [
    {"until": 1000, "parameters": {"fake-detector.gain": 5}}, {"parameters": {"fake-detector.gain": 6}}]})";

}  // namespace

class TestPipeline final : public QObject {
  Q_OBJECT

 private Q_SLOTS:
  void ownersInOrder() {
    Rig rig(configurationWith());
    QCOMPARE(rig.pipeline->parameterOwners(),
             (std::vector<std::string>{kDetectorId, "fusion", "tracker", "pipeline", "fake-identifier", "fake-solver",
                                       "fake-filter"}));
    QVERIFY(rig.pipeline->schemaOf("tracker") != nullptr);
    QVERIFY(rig.pipeline->schemaOf("absent") == nullptr);
  }

  // Every stage runs and times itself under its name, in the order of the path.
  void stagesRunInOrder() {
    Rig rig(configurationWith());
    QVERIFY(rig.runToTracking());
    const FrameResult result = rig.step();
    std::vector<std::string> stages;
    for (const auto& timing : result.timings) stages.push_back(timing.stage);
    QCOMPARE(stages, (std::vector<std::string>{"detect.fake-detector", "fusion", "track", "identify", "solve", "filter"}));
    QCOMPARE(result.identities.size(), rig.uuv.leds.size());
    QVERIFY(result.measurement && result.measurement->valid);
    QVERIFY(result.estimate && result.estimate->valid);
    QVERIFY(!result.single_frame);
  }

  // Frames whose exposure is unknown (a video file) are tracked and posed like any other; the
  // result says the exposure and gain are unknown (NaN, "nan" in the results CSV) and no
  // exposure command is built from them.
  void unknownExposureStaysUnknown() {
    Rig rig(configurationWith());
    rig.exposure_known = false;
    QTemporaryDir directory;
    const std::string path = directory.filePath("results.csv").toStdString();
    auto writer = ResultsCsvWriter::create(path, rig.uuv);
    QVERIFY(writer);
    bool tracking = false, posed = false;
    for (int i = 0; i < 200; ++i) {
      const FrameResult result = rig.step();
      QVERIFY(std::isnan(result.exposure_us));
      QVERIFY(std::isnan(result.gain_db));
      QVERIFY(!result.exposure_command_us);
      tracking = tracking || result.state == TrackerState::Tracking;
      posed = posed || (result.measurement && result.measurement->valid);
      for (const auto& event : result.events)
        QVERIFY2(event.find("applied exposure") == std::string::npos && event.find(" 0 us") == std::string::npos &&
                     event.find("nan") == std::string::npos,
                 event.c_str());
      QVERIFY(writer.value()->write(result));
    }
    QVERIFY(tracking);
    QVERIFY(posed);
    QVERIFY(writer.value()->finish());
    auto table = readCsv(path);
    QVERIFY2(table, table ? "" : table.error().c_str());
    QCOMPARE(table->rows.size(), std::size_t{200});
    for (const auto& row : table->rows) {
      QCOMPARE(row[static_cast<std::size_t>(table->columnIndex("exposure_us"))], std::string("nan"));
      QCOMPARE(row[static_cast<std::size_t>(table->columnIndex("gain_db"))], std::string("nan"));
      QCOMPARE(row[static_cast<std::size_t>(table->columnIndex("exposure_cmd_us"))], std::string("nan"));
    }
  }

  // Tracking: identification and the solver get the previous pose; the filter sees every frame.
  void trackingPassesThePreviousPose() {
    Rig rig(configurationWithoutModelFit());
    QVERIFY(rig.runToTracking());
    const int frames_before = static_cast<int>(rig.next_frame);
    for (int i = 0; i < 10; ++i) rig.step();
    QVERIFY(rig.calls.solve_calls >= 10);
    QCOMPARE(rig.calls.solve_with_prior, rig.calls.solve_calls - 1);  // all but the first, cold, solve
    QCOMPARE(rig.calls.identify_calls, frames_before + 10);  // every frame, with candidates or not
    QCOMPARE(rig.calls.identify_with_prior, rig.calls.identify_with_candidates - 1);
    QCOMPARE(rig.calls.filter_updates, frames_before + 10);
    QCOMPARE(rig.calls.identifier_resets, 0);
  }

  // Single frame: no tracker, no schedule, no prior, no warm start, no filter history; every
  // certain detection is identified on the first frame already.
  void singleFrameSolvesEachFrameAlone() {
    Configuration configuration = configurationWith(kGainSchedule);
    configuration.parameters["pipeline"] = QJsonObject{{"mode", "single_frame"}};
    Rig rig(configuration);
    const int resets_before = rig.calls.identifier_resets;
    for (int i = 0; i < 30; ++i) {
      const FrameResult result = rig.step();
      QVERIFY(result.single_frame);
      QVERIFY(result.state == TrackerState::Initializing);
      QVERIFY(result.tracks.empty());
      QCOMPARE(result.identities.size(), rig.uuv.leds.size());
      QVERIFY(result.measurement && result.measurement->valid);
      QVERIFY(!result.estimate);
      QVERIFY(!result.exposure_command_us);
      QVERIFY(!rig.pipeline->takeSourceCommands().exposure_us);
    }
    QCOMPARE(rig.calls.solve_calls, 30);
    QCOMPARE(rig.calls.solve_with_prior, 0);
    QCOMPARE(rig.calls.identify_with_prior, 0);
    QCOMPARE(rig.calls.identifier_resets, resets_before + 30);
    QCOMPARE(rig.calls.filter_updates, 0);
    for (const auto& values : rig.calls.detector_parameters) QCOMPARE(values.getDouble("gain", 0.0), 1.0);
  }

  // The same schedule in tracking mode does reach the detector.
  void trackingAppliesTheSchedule() {
    Rig rig(configurationWith(kGainSchedule));
    rig.step();
    QVERIFY(!rig.calls.detector_parameters.empty());
    QCOMPARE(rig.calls.detector_parameters.back().getDouble("gain", 0.0), 5.0);
    QCOMPARE(rig.pipeline->valuesOf(kDetectorId).getDouble("gain", 0.0), 5.0);
  }

  // Switching to single frame live drops what tracking built up.
  void enteringSingleFrameForgetsTheHistory() {
    Rig rig(configurationWith());
    QVERIFY(rig.runToTracking());
    rig.step();
    QVERIFY(rig.pipeline->setParameter("pipeline", "mode", std::string("single_frame")));
    QVERIFY(rig.pipeline->trackerState() == TrackerState::Initializing);
    const int with_prior = rig.calls.solve_with_prior;
    rig.step();
    QCOMPARE(rig.calls.solve_with_prior, with_prior);
  }

  // A value the owner refuses leaves the previous one in force, in the table and in the owner.
  void refusedParameterRollsBack_data() {
    QTest::addColumn<QString>("owner");
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("refused");
    QTest::addColumn<QString>("reason");
    QTest::addColumn<int>("applied");  // setParameters calls the detector sees
    // Refused by the owner: the old values are given back to it.
    QTest::newRow("the plugin's own rule") << kDetectorId << "gain" << 7.0 << "not allowed" << 1;
    // Refused by the schema: the owner never sees the value.
    QTest::newRow("out of the schema's range") << kDetectorId << "gain" << 11.0 << "maximum" << 0;
    QTest::newRow("the tracker's consistency") << "tracker" << "exposure_low_area_px" << 1.0e6
                                               << "must be below exposure_high_area_px" << 0;
  }
  void refusedParameterRollsBack() {
    QFETCH(QString, owner);
    QFETCH(QString, name);
    QFETCH(double, refused);
    QFETCH(QString, reason);
    QFETCH(int, applied);
    Rig rig(configurationWith());
    const ParameterSet before = rig.pipeline->valuesOf(owner.toStdString());
    const std::size_t applied_before = rig.calls.detector_parameters.size();
    const Status status = rig.pipeline->setParameter(owner.toStdString(), name.toStdString(), refused);
    QVERIFY(!status);
    QVERIFY2(QString::fromStdString(status.message()).contains(reason), status.message().c_str());
    QVERIFY(rig.pipeline->valuesOf(owner.toStdString()).values() == before.values());
    QCOMPARE(rig.calls.detector_parameters.size(), applied_before + static_cast<std::size_t>(applied));
    QVERIFY(rig.calls.detector_parameters.back().values() == rig.pipeline->valuesOf(kDetectorId).values());
    QVERIFY(rig.pipeline->setParameter(owner.toStdString(), name.toStdString(),
                                       std::get<double>(findSpec(*rig.pipeline->schemaOf(owner.toStdString()),
                                                                 name.toStdString())->default_value)));
  }

  // A source that stops delivering (timeout, disconnection): each missing frame tells the
  // tracker that time passed without LEDs, so that it goes Lost after its own lost_after_s of
  // frame time; the results have no frame, carry the last sequence and the time given, and say
  // why once. Frames coming back are tracked again.
  void missingFramesTakeTheTrackerToLost() {
    Rig rig(configurationWith());
    QVERIFY(rig.runToTracking());
    const FrameResult last = rig.step();
    QVERIFY(last.state == TrackerState::Tracking);
    const double lost_after_s = rig.pipeline->tracker().settings().lost_after_s;
    const std::int64_t step_ns = 50'000'000;
    std::optional<double> lost_after_gap_s;
    int why_events = 0;
    for (int i = 1; i <= 100 && !lost_after_gap_s; ++i) {
      const std::int64_t time_ns = last.timestamp_ns + i * step_ns;
      const FrameResult missing = rig.pipeline->processMissingFrame("camera 'cam' is disconnected", time_ns);
      QVERIFY(!missing.frame);
      QCOMPARE(missing.sequence, last.sequence);
      QCOMPARE(missing.timestamp_ns, time_ns);
      QVERIFY(missing.detections.empty());
      for (const auto& event : missing.events)
        why_events += QString::fromStdString(event).contains("camera 'cam' is disconnected");
      if (missing.state == TrackerState::Lost) lost_after_gap_s = static_cast<double>(time_ns - last.timestamp_ns) * 1e-9;
      else QVERIFY(missing.state == TrackerState::Tracking);
    }
    QVERIFY2(lost_after_gap_s, "the tracker never went Lost without frames");
    QVERIFY(*lost_after_gap_s >= lost_after_s - 1e-6);
    QVERIFY(*lost_after_gap_s <= lost_after_s + step_ns * 1e-9 + 1e-6);
    QCOMPARE(why_events, 1);  // said once, not on every missing frame
    // The clock of missing frames never runs backwards, whatever the caller estimates.
    const FrameResult early = rig.pipeline->processMissingFrame("again", last.timestamp_ns);
    QVERIFY(early.timestamp_ns >= last.timestamp_ns + step_ns);
    // Frames again, later than the gap: tracked again.
    rig.next_frame += static_cast<std::uint64_t>(std::ceil((*lost_after_gap_s + 0.1) / kFramePeriodS));
    bool tracking = false;
    for (int i = 0; i < 100 && !tracking; ++i) tracking = rig.step().state == TrackerState::Tracking;
    QVERIFY(tracking);
  }

  // In single-frame mode no tracker runs: a missing frame changes no state.
  void missingFrameInSingleFrameModeKeepsNoState() {
    Rig rig(configurationWith());
    QVERIFY(rig.pipeline->setParameter("pipeline", "mode", std::string("single_frame")));
    rig.step();
    const FrameResult missing = rig.pipeline->processMissingFrame("timeout", 5'000'000'000);
    QVERIFY(missing.single_frame);
    QVERIFY(!missing.frame);
    QVERIFY(missing.state == rig.pipeline->trackerState());
  }

  // Leaving Tracking: the next pose is a cold start and the identifier forgets; the filter
  // coasts through Lost and forgets only when the tracker is back in Initializing.
  void leavingTrackingResetsTheHistory() {
    Rig rig(configurationWithoutModelFit());
    QVERIFY(rig.runToTracking());
    rig.step();
    rig.visible = false;
    bool lost = false;
    for (int i = 0; i < 30 && !lost; ++i) lost = rig.step().state == TrackerState::Lost;
    QVERIFY(lost);
    QCOMPARE(rig.calls.identifier_resets, 1);
    QCOMPARE(rig.calls.filter_resets, 0);
    rig.visible = true;
    const int solves = rig.calls.solve_calls;
    const int with_prior = rig.calls.solve_with_prior;
    for (int i = 0; i < 60 && rig.calls.solve_calls == solves; ++i) rig.step();
    QVERIFY(rig.calls.solve_calls > solves);
    QCOMPARE(rig.calls.solve_with_prior, with_prior);  // the first solve back is cold
    QCOMPARE(rig.calls.filter_resets, 0);
    // Lost for good: Initializing, and the filter forgets.
    rig.visible = false;
    bool initializing = false;
    for (int i = 0; i < 300 && !initializing; ++i) initializing = rig.step().state == TrackerState::Initializing;
    QVERIFY(initializing);
    QCOMPARE(rig.calls.filter_resets, 1);
  }

  // Without an identifier nothing is identified and no pose is solved.
  void nothingIdentifiedWithoutAnIdentifier() {
    Rig rig(configurationWith(), false);
    QVERIFY(rig.runToTracking());
    const FrameResult result = rig.step();
    QCOMPARE(result.tracks.size(), rig.uuv.leds.size());
    QVERIFY(result.identities.empty());
    QVERIFY(!result.measurement);
  }

  // The identifier runs on every frame, with or without candidates; what it returns is
  // checked: each detection and each LED named once, indices in range.
  void identifierRunsEveryFrameAndIsChecked() {
    Rig rig(configurationWith());
    rig.visible = false;
    rig.step();
    QCOMPARE(rig.calls.identify_calls, 1);
    QCOMPARE(rig.calls.identify_with_candidates, 0);
    rig.visible = true;
    rig.calls.extra_identity = true;  // the fake names LED 0 twice and a detection out of range
    QVERIFY(rig.runToTracking());
    const FrameResult result = rig.step();
    QCOMPARE(result.identities.size(), rig.uuv.leds.size());
    bool dropped = false;
    for (const auto& event : result.events) dropped = dropped || event.find("dropped") != std::string::npos;
    QVERIFY(dropped);
  }

  // A pose solved from identities the identifier calls ambiguous (a symmetric assignment fits
  // as well) is flagged ambiguous, however well it fits.
  void ambiguousIdentitiesMakeAnAmbiguousPose() {
    Rig rig(configurationWith());
    QVERIFY(rig.runToTracking());
    const FrameResult clear = rig.step();
    QVERIFY(clear.measurement && clear.measurement->valid);
    QVERIFY(!clear.measurement->ambiguous);
    rig.calls.ambiguous_identities = true;
    const FrameResult twin = rig.step();
    QVERIFY(twin.measurement && twin.measurement->valid);
    QVERIFY(twin.measurement->ambiguous);
    QVERIFY(twin.measurement->message.find("ambiguous identification") != std::string::npos);
  }

  // What a user writes must exist; what the shipped defaults name may be left out.
  void unknownOwnersAndScheduleStages_data() {
    QTest::addColumn<QByteArray>("parameters");
    QTest::addColumn<QByteArray>("schedule");
    QTest::addColumn<bool>("schedule_from_defaults");
    QTest::addColumn<QString>("reason");  // empty: builds
    QTest::newRow("user parameters for an absent owner") << QByteArray(R"({"absent": {"x": 1}})") << QByteArray("{}")
                                                         << false << "parameters for 'absent'";
    QTest::newRow("user schedule names an absent owner")
        << QByteArray("{}") << QByteArray(R"({"by": "separation_px", "stages": [{"parameters": {"absent.x": 1}}]})")
        << false << "absent";
    QTest::newRow("shipped schedule names an absent owner")
        << QByteArray("{}") << QByteArray(R"({"by": "separation_px", "stages": [{"parameters": {"absent.x": 1}}]})")
        << true << "";
    QTest::newRow("user schedule out of range")
        << QByteArray("{}") << QByteArray(R"({"by": "separation_px", "stages": [{"parameters": {"fake-detector.gain": 99}}]})")
        << false << "fake-detector.gain";
  }
  void unknownOwnersAndScheduleStages() {
    QFETCH(QByteArray, parameters);
    QFETCH(QByteArray, schedule);
    QFETCH(bool, schedule_from_defaults);
    QFETCH(QString, reason);
    Configuration configuration = configurationWith();
    const QJsonObject owners = QJsonDocument::fromJson(parameters).object();
    for (auto it = owners.begin(); it != owners.end(); ++it)
      configuration.parameters[it.key().toStdString()] = it.value().toObject();
    configuration.schedule = QJsonDocument::fromJson(schedule).object();
    configuration.schedule_from_defaults = schedule_from_defaults;
    Calls calls;
    bool visible = true;
    auto camera = loadCameraModel(DOCKSIGHT_RESOURCE_DIR "/models/camera-696x520.json");
    auto uuv = loadUuvModel(DOCKSIGHT_RESOURCE_DIR "/models/iver2-5led.json");
    QVERIFY(camera && uuv);
    PipelineComponents components;
    components.detectors.push_back(
        {kDetectorId, std::make_unique<ProjectingDetector>(calls, camera.value(), uuv.value(), visible), detectorSchema()});
    components.camera = camera.value();
    components.uuv = uuv.value();
    const auto built = Pipeline::fromComponents(std::move(components), configuration);
    if (reason.isEmpty()) {
      QVERIFY2(built, built.isOk() ? "" : built.error().c_str());
    } else {
      QVERIFY(!built);
      QVERIFY2(QString::fromStdString(built.error()).contains(reason), built.error().c_str());
    }
  }
};

QTEST_GUILESS_MAIN(TestPipeline)
#include "tst_pipeline.moc"
