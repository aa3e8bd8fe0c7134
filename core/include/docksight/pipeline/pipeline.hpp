#pragma once
// The per-frame path, one call per stage with its inputs and outputs in view:
//   acquire -> detect -> fuse -> track -> identify -> solve -> filter -> FrameResult -> outputs.
// Everything a frame produced is in its one FrameResult; every result, with a pose or without,
// is handed to each output (which never blocks).
//
// The pipeline never blocks on a sink. It does not touch the source while processing: the
// exposure and gain it wants applied are read with takeSourceCommands() by whoever drives the
// source (step() here, the acquisition thread in PipelineRunner), so that only one thread ever
// talks to a camera.
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/config.hpp"
#include "docksight/frame_result.hpp"
#include "docksight/interfaces/frame_source.hpp"
#include "docksight/interfaces/led_detector.hpp"
#include "docksight/interfaces/led_identifier.hpp"
#include "docksight/interfaces/pose_filter.hpp"
#include "docksight/interfaces/pose_output.hpp"
#include "docksight/interfaces/pose_solver.hpp"
#include "docksight/parameters.hpp"
#include "docksight/pipeline/pipeline_settings.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

class PluginRegistry;
class Tracker;
class DetectionStage;
class IdentificationStage;
class SolverStage;
class PixelNoiseScale;
class FilterStage;
class OutputStage;
class ParameterOwnerTable;
class StageLog;
struct FusionParameters;
struct ModelFit;

enum class ExposureMode { Auto = 1, Manual };

// One plugin instance in a role, with the id and schema it was created under.
template <typename Interface>
struct PluginSlot final {
  std::string id;
  std::unique_ptr<Interface> instance;
  ParameterSchema schema;

  explicit operator bool() const { return instance != nullptr; }
};

struct PipelineComponents final {
  PluginSlot<FrameSource> source;              // optional: process() works without one
  std::vector<PluginSlot<LedDetector>> detectors;
  PluginSlot<LedIdentifier> identifier;        // optional: the interim layout rule otherwise
  PluginSlot<PoseSolver> solver;               // optional: no pose otherwise
  PluginSlot<PoseFilter> filter;               // optional
  std::vector<PluginSlot<PoseOutput>> outputs; // zero or more; opened when the pipeline is built
  CameraModel camera;
  UuvModel uuv;
};

struct SourceCommands final {
  std::optional<double> exposure_us;
  std::optional<double> gain_db;
  // The source's parameters in force, after a live change: applied with configure() on the
  // thread that drives the source, never while it is inside grab().
  std::optional<ParameterSet> source_parameters;
};

class Pipeline final {
 public:
  // Builds every component the configuration names through the registry, checks every
  // parameter and the stage schedule, and configures the source; nothing runs yet.
  static Result<std::unique_ptr<Pipeline>> create(PluginRegistry& registry, const Configuration& configuration);
  // From components built by the caller (tests, fakes). `configuration` supplies parameters
  // and the schedule only.
  static Result<std::unique_ptr<Pipeline>> fromComponents(PipelineComponents components,
                                                          const Configuration& configuration);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  // Source lifecycle (open + start, stop + close).
  Status start();
  void stop();

  // Grabs one frame, processes it and applies the resulting commands to the source. A source
  // that timed out or lost its device gives processMissingFrame()'s result (no frame), so
  // that the tracker sees the time pass; the source's health changes are events.
  Result<FrameResult> step();
  // Runs every stage on one frame. Never throws; a failing stage adds an event and the later
  // stages see its absence. A frame no stage can use (unreadable, or another size than the
  // camera model) is skipped with the reason in FrameResult::frame_problem.
  FrameResult process(const FramePtr& frame);
  // Time passes without a frame (the source timed out or is disconnected, for `why`): the
  // tracker runs with no detections at `time_ns` on the frames' clock, so that its own loss
  // timing moves it to Lost and on. The result has no frame, the last frame's sequence, this
  // time, the state and, on the first missing frame after a delivered one, an event with `why`.
  FrameResult processMissingFrame(const std::string& why, std::int64_t time_ns);
  // The frames' clock at the steady-clock moment `when`, from the last processed frame's
  // stamp and the time elapsed since it was processed (a missing frame has no stamp of its own).
  std::int64_t frameTimeAt(std::chrono::steady_clock::time_point when) const;
  // The exposure/gain the last process() wants the source to apply (once; then cleared).
  SourceCommands takeSourceCommands();
  // Applies `commands` to the source; returns why it failed. The source's applied values are
  // read back on the next frame.
  Status applySourceCommands(const SourceCommands& commands);

  // Live controls, between frames.
  Status setParameter(const std::string& owner, const std::string& name, const ParameterValue& value);
  void setIgnoreMask(const cv::Mat& mask);  // CV_8UC1, non-zero = ignored; empty clears
  cv::Mat ignoreMask() const { return ignore_mask_; }
  void setExposureMode(ExposureMode mode);
  ExposureMode exposureMode() const { return exposure_mode_; }
  Status setManualExposure(double exposure_us);
  Status setManualGain(double gain_db);
  void reset();  // tracker to Initializing, identifier and filter forget their history

  // Owners: detector ids, "fusion", "tracker", "pipeline", the source, identifier, solver,
  // filter and output ids.
  std::vector<std::string> parameterOwners() const;
  const ParameterSchema* schemaOf(const std::string& owner) const;
  // Values in force for an owner: defaults, then configured values, then the schedule's.
  ParameterSet valuesOf(const std::string& owner) const;

  const CameraModel& camera() const { return components_.camera; }
  const UuvModel& uuv() const { return components_.uuv; }
  FrameSource* source() { return components_.source.instance.get(); }
  const std::string& sourceId() const { return components_.source.id; }
  const SourceCapabilities& sourceCapabilities() const { return capabilities_; }
  std::vector<std::string> detectorIds() const;
  const std::string& solverId() const { return components_.solver.id; }
  std::vector<std::string> outputIds() const;
  // What each output has sent, dropped and failed so far, in outputIds() order.
  std::vector<OutputCounters> outputCounters() const;
  PipelineMode mode() const { return settings_.mode; }
  TrackerState trackerState() const;
  const Tracker& tracker() const { return *tracker_; }

 private:
  explicit Pipeline(PipelineComponents components);
  Status buildOwnerTable();
  Status configure(const Configuration& configuration);
  Status applyOwner(const std::string& owner);
  void applySchedule(const std::map<std::string, ParameterSet>& scheduled);

  // The stages' glue: what each stage reads from the frame and from the one before.
  bool acquire(const FramePtr& frame, FrameResult& result) const;
  void runStages(const FramePtr& frame, FrameResult& result);
  DetectorInput detectorInputFor(const Frame& frame) const;
  void track(const Frame* frame, double frame_time_s, double applied_exposure_us, bool exposure_known,
             cv::Size image_size, FrameResult& result, StageLog& log);
  // Model-vouched acquisition: identifies and solves `candidates` (indices into the result's
  // detections) as the UUV model, cold, leaving no identification history behind.
  ModelFit fitModel(const Frame* frame, const FrameResult& result, const std::vector<std::size_t>& candidates);
  // A three-LED pose far from the last pose of four or more LEDs is made invalid (a wrong P3P
  // root or identity); the reason is an event.
  void rejectThreeLedJump(double frame_time_s, FrameResult& result) const;
  std::vector<std::size_t> identificationCandidates(const FrameResult& result) const;
  std::optional<Pose> priorPose() const;

  PipelineComponents components_;
  std::unique_ptr<DetectionStage> detection_;
  std::unique_ptr<FusionParameters> fusion_;
  std::unique_ptr<Tracker> tracker_;
  std::unique_ptr<IdentificationStage> identification_;
  std::unique_ptr<SolverStage> solving_;
  std::unique_ptr<PixelNoiseScale> noise_scale_;  // the tracking flow's learned pixel noise
  std::unique_ptr<FilterStage> filtering_;
  std::unique_ptr<OutputStage> outputs_;
  std::unique_ptr<ParameterOwnerTable> owners_;
  PipelineSettings settings_;
  std::map<std::string, ParameterSet> configured_;  // by owner, validated
  std::map<std::string, ParameterSet> scheduled_;   // by owner, from the tracker's schedule
  SourceCapabilities capabilities_;
  cv::Mat ignore_mask_;
  std::vector<cv::Rect> next_regions_;
  std::vector<Track> followed_tracks_;  // this frame's tracks, confirmed and tentative (IdentifierInput)
  ExposureMode exposure_mode_ = ExposureMode::Auto;
  SourceCommands pending_;
  std::optional<double> manual_exposure_us_;
  std::optional<double> manual_gain_db_;
  std::optional<Pose> last_pose_;  // the last valid 6-DOF pose while tracking
  // The last pose that may predict the LEDs for the active search, and its frame time.
  std::optional<Pose> search_pose_;
  double search_pose_time_s_ = 0.0;
  TrackerState last_state_ = TrackerState::Initializing;
  bool started_ = false;
  // The last processed frame: what a missing frame carries on from.
  std::uint64_t last_sequence_ = 0;
  std::int64_t last_frame_ns_ = 0;
  std::chrono::steady_clock::time_point last_frame_processed_{};
  double last_exposure_us_ = 0.0;
  bool last_exposure_known_ = true;
  double last_gain_db_ = 0.0;
  cv::Size last_image_size_{};
  bool frame_missing_ = false;  // since the last delivered frame
  std::int64_t last_missing_ns_ = 0;
  SourceHealth source_health_;  // step()'s last reading
};

std::string toString(ExposureMode mode);

}  // namespace docksight::core
