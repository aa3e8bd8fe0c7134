#pragma once
// A sequence directory: camera.json, uuv.json, frames/000000.png ..., frames.csv
// (frame, timestamp_s, exposure_us, gain_db, and optionally significant_bits and timestamp_ns,
// the exact source clock a recording keeps; when present it is the frame's time) and optional
// truth.csv. Written by the simulator
// and the CLI, read by the sequence source and `docksight-cli process/eval`.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "docksight/camera_model.hpp"
#include "docksight/frame.hpp"
#include "docksight/io/csv.hpp"
#include "docksight/status.hpp"
#include "docksight/uuv_model.hpp"

namespace docksight::core {

class TruthCsvWriter;

class SequenceWriter final {
 public:
  // Creates `directory` (and frames/). Refuses a directory that already holds a sequence
  // (frames.csv), so that no recording is overwritten by accident, and one that holds anything
  // else unless `into_non_empty_directory`. camera.json takes its pixel format from the first
  // frame; every frame must have it.
  static Result<std::unique_ptr<SequenceWriter>> create(const std::string& directory, const CameraModel& camera,
                                                        const UuvModel& uuv, bool into_non_empty_directory = false);
  ~SequenceWriter();
  // Writes the frame's PNG (8- or 16-bit), its frames.csv row and, when it carries ground
  // truth, its truth.csv row. Frames are numbered in the order written.
  Status write(const Frame& frame);
  // frames.csv and truth.csv appear, whole, with every frame written; without finish() the
  // directory holds no sequence (no frames.csv).
  Status finish();
  std::size_t framesWritten() const { return frames_written_; }

 private:
  SequenceWriter() = default;
  std::string directory_;
  CameraModel camera_;
  UuvModel uuv_;
  std::unique_ptr<CsvWriter> frames_csv_;
  std::unique_ptr<TruthCsvWriter> truth_csv_;
  std::size_t frames_written_ = 0;
};

// What a frames.csv row may say: beyond these the recording is implausible (a timestamp that
// would not fit the nanosecond clock, an exposure of hours, a gain no camera has).
inline constexpr double kMaxFrameNumber = 1.0e12;
inline constexpr double kMaxTimestamp_s = 9.0e9;
inline constexpr double kMaxExposure_us = 1.0e8;
inline constexpr double kMinGain_db = -60.0;
inline constexpr double kMaxGain_db = 100.0;

struct SequenceFrameInfo final {
  std::uint64_t frame = 0;
  double timestamp_s = 0.0;
  std::optional<std::int64_t> timestamp_ns;  // exact, when frames.csv has the column
  double exposure_us = 0.0;
  double gain_db = 0.0;
  bool exposure_known = true;  // false: exposure_us and gain_db were "nan" (a source that did not know)
  int significant_bits = 0;  // 0: the PNG's own depth (8 or 16)
};

// The pixel format an image is (mono8, mono16, bgr8), or none for another type.
std::optional<PixelFormat> pixelFormatOf(const cv::Mat& image);

// True when `path` is one of the files of the sequence directory `directory` (camera.json,
// uuv.json, frames.csv, truth.csv, a simulated world's truth-camera.json, truth-uuv.json and
// error-budget.json, anything under frames/): an output that would overwrite it is refused.
bool isSequenceFile(const std::string& directory, const std::string& path);

// frames.csv's rows (a parsed table); `context` (the file name) begins every message. Frame
// numbers increase, timestamps do not go back, and every value is within the limits above.
Result<std::vector<SequenceFrameInfo>> framesFromCsv(const CsvTable& table, const std::string& context);

// A frame's image from its encoded file contents (PNG, 8- or 16-bit, mono or BGR). The PNG's
// header is read first: an image larger than a camera model may be (kMaxImagePixels), or of
// another size than `expected_size` when given, is refused before any pixel is allocated.
Result<cv::Mat> decodeFrameImage(std::span<const std::uint8_t> encoded, const std::string& context,
                                 std::optional<cv::Size> expected_size = std::nullopt);

class SequenceReader final {
 public:
  static Result<std::unique_ptr<SequenceReader>> open(const std::string& directory);

  const CameraModel& camera() const { return camera_; }
  const UuvModel& uuv() const { return uuv_; }
  std::size_t frameCount() const { return frames_.size(); }
  bool hasTruth() const { return !truth_.empty(); }
  const std::vector<SequenceFrameInfo>& frames() const { return frames_; }
  // Loads frame `index` (0-based row of frames.csv) with its truth when present.
  Result<FramePtr> read(std::size_t index) const;

 private:
  SequenceReader() = default;
  std::string directory_;
  CameraModel camera_;
  UuvModel uuv_;
  std::vector<SequenceFrameInfo> frames_;
  std::vector<std::shared_ptr<const GroundTruth>> truth_;  // parallel to frames_, or empty
};

// truth.csv: frame, x_m, y_m, z_m (camera axes xi/mu/nu), roll_deg, pitch_deg, yaw_deg, then
// per LED <id>_visible, <id>_u_px, <id>_v_px.
class TruthCsvWriter final {
 public:
  static Result<std::unique_ptr<TruthCsvWriter>> create(const std::string& path, const UuvModel& uuv,
                                                        OutputMode mode = OutputMode::WholeAtEnd);
  Status write(std::uint64_t frame, const GroundTruth& truth);
  Status flush();
  std::uint64_t bytesFlushed() const { return csv_->bytesFlushed(); }
  // The file appears, whole, at its name (see CsvWriter).
  Status finish();

 private:
  TruthCsvWriter() = default;
  std::unique_ptr<CsvWriter> csv_;
  std::size_t led_count_ = 0;
};

// Truth rows by frame number; the LED columns must match `uuv`.
Result<std::vector<std::pair<std::uint64_t, GroundTruth>>> truthFromCsv(const CsvTable& table, const UuvModel& uuv,
                                                                         const std::string& context);
Result<std::vector<std::pair<std::uint64_t, GroundTruth>>> readTruthCsv(const std::string& path,
                                                                         const UuvModel& uuv);

}  // namespace docksight::core
