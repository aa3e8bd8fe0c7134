#pragma once
// Replays a sequence directory as a frame source. A recording cannot obey exposure commands:
// capabilities say so, and the applied exposure is the recorded one.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "docksight/interfaces/frame_source.hpp"
#include "docksight/io/sequence.hpp"
#include "docksight/parameter_binding.hpp"

namespace docksight::plugins::sequence {

// Each member is a parameter of metadata.json.
struct SequenceSettings final {
  std::string path;
  bool real_time{};
  double speed{};
  double max_gap_s{};
  bool loop{};
  std::size_t start_frame{};
  std::string exposure_commands;
};

const core::ParameterBinder<SequenceSettings>& sequenceParameterBinder();

class SequenceSource final : public core::FrameSource {
 public:
  SequenceSource();

  core::Status configure(const core::ParameterSet& parameters) override;
  core::Status open() override;
  core::Status start() override;
  core::Status stop() override;
  void close() override;
  core::Result<core::FramePtr> grab() override;
  core::SourceCapabilities capabilities() const override;
  core::Status setExposure(double exposure_us) override;
  double exposureUs() const override { return last_exposure_us_; }
  core::Status setGain(double gain_db) override;
  double gainDb() const override { return last_gain_db_; }
  core::CameraModel cameraModel() const override;
  std::optional<core::UuvModel> uuvModel() const override;

 private:
  bool acceptsRecordedCommands() const;

  SequenceSettings settings_;
  std::unique_ptr<core::SequenceReader> reader_;
  // What the recorded camera could do, from recording.json; none for other sequences.
  std::optional<core::SourceCapabilities> recorded_;
  std::size_t next_index_ = 0;
  bool running_ = false;
  double last_exposure_us_ = 0.0;
  double last_gain_db_ = 0.0;
  // Real-time pacing: when the last frame was due, and its timestamp.
  std::optional<std::chrono::steady_clock::time_point> last_due_;
  double last_timestamp_s_ = 0.0;
};

}  // namespace docksight::plugins::sequence
