#include "docksight/io/recording_writer.hpp"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <optional>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "docksight/detection/detections_csv.hpp"
#include "docksight/io/json_file.hpp"
#include "docksight/io/model_files.hpp"
#include "docksight/io/results_csv.hpp"
#include "docksight/io/sequence.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

constexpr int kManifestVersion = 1;

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm parts{};
  gmtime_r(&now, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &parts);
  return text;
}

// The shortest text that reads back as the same double: a replay must see exactly the
// timestamps and exposures the run saw.
std::string exactNumber(double value) {
  char text[32];
  if (std::isnan(value)) return "nan";
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  if (error != std::errc()) return "nan";
  return std::string(text, end);
}

// Writes `bytes` to a temporary name in `frames/` and renames it into place, so that a frame
// file is either absent or whole.
Status writeFrameFile(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  const fs::path partial = path.parent_path() / ("." + path.filename().string() + ".partial");
  const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return Status::error(path.string() + ": cannot create: " + std::strerror(errno));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? std::strerror(errno) : "no space written";
      ::close(fd);
      ::unlink(partial.c_str());
      return Status::error(path.string() + ": write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(partial.c_str());
    return Status::error(path.string() + ": close failed: " + why);
  }
  if (::rename(partial.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(partial.c_str());
    return Status::error(path.string() + ": cannot move into place: " + why);
  }
  return Status::ok();
}

}  // namespace

struct RecordingWriter::Files final {
  std::unique_ptr<CsvWriter> frames;
  std::unique_ptr<TruthCsvWriter> truth;  // from the first frame that carries truth
  std::unique_ptr<ResultsCsvWriter> results;
  std::unique_ptr<DetectionsCsvWriter> detections;
  std::optional<PixelFormat> pixel_format;  // the first frame's; every frame must have it
  std::optional<std::uint64_t> last_sequence;
  bool any_frame_without_truth = false;
  std::uint64_t frame_bytes = 0;
  std::vector<std::uint8_t> encoded;  // reused for each frame
  std::chrono::steady_clock::time_point last_manifest{};

  std::uint64_t bytesWritten() const {
    return frame_bytes + frames->bytesFlushed() + (truth ? truth->bytesFlushed() : 0) + results->bytesFlushed() +
           detections->bytesFlushed();
  }
};

Result<std::unique_ptr<RecordingWriter>> RecordingWriter::start(const std::string& directory, const CameraModel& camera,
                                                                const UuvModel& uuv, const QJsonObject& description,
                                                                const QJsonObject& configuration,
                                                                RecordingOptions options) {
  if (options.queue_frames == 0) return Status::error("recording: the queue must hold at least one frame");
  if (options.png_compression < 0 || options.png_compression > 9)
    return Status::error("recording: the PNG compression level must be 0..9");
  std::error_code error;
  const fs::file_status status = fs::status(directory, error);
  if (error && error != std::errc::no_such_file_or_directory)
    return Status::error(directory + ": cannot record here: " + error.message());
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) return Status::error(directory + ": exists and is not a directory");
    const bool empty = fs::is_empty(directory, error);
    if (error) return Status::error(directory + ": cannot read: " + error.message());
    if (!empty) return Status::error(directory + ": is not empty; a recording goes into a new directory");
  }
  error.clear();
  fs::create_directories(fs::path(directory) / "frames", error);
  if (error) return Status::error(directory + ": cannot create: " + error.message());

  std::unique_ptr<RecordingWriter> writer(new RecordingWriter());
  writer->directory_ = directory;
  writer->camera_ = camera;
  writer->uuv_ = uuv;
  writer->description_ = description;
  writer->options_ = options;
  writer->started_utc_ = utcNow();
  const fs::path root(directory);
  if (auto s = saveCameraModel((root / "camera.json").string(), camera); !s) return s;
  if (auto s = saveUuvModel((root / "uuv.json").string(), uuv); !s) return s;
  if (!configuration.isEmpty())
    if (auto s = writeJsonAtomically((root / "configuration.json").string(), configuration); !s) return s;

  auto files = std::make_unique<Files>();
  auto frames = CsvWriter::create((root / "frames.csv").string(),
                                  {"frame", "timestamp_s", "exposure_us", "gain_db", "significant_bits", "timestamp_ns"},
                                  OutputMode::Streaming);
  if (!frames) return frames.status();
  files->frames = std::move(frames).value();
  auto results = ResultsCsvWriter::create((root / "results.csv").string(), uuv, OutputMode::Streaming);
  if (!results) return results.status();
  files->results = std::move(results).value();
  auto detections = DetectionsCsvWriter::create((root / "detections.csv").string(), OutputMode::Streaming);
  if (!detections) return detections.status();
  files->detections = std::move(detections).value();
  writer->files_ = std::move(files);
  if (auto s = writer->writeManifest("recording"); !s) return s;
  writer->files_->last_manifest = std::chrono::steady_clock::now();
  writer->thread_ = std::thread([raw = writer.get()] { raw->writerLoop(); });
  return writer;
}

RecordingWriter::~RecordingWriter() {
  if (thread_.joinable()) (void)finish();
}

bool RecordingWriter::submit(std::shared_ptr<const FrameResult> result, Submit mode) {
  {
    std::unique_lock lock(mutex_);
    ++stats_.frames_submitted;
    if (mode == Submit::WaitForRoom)
      room_ready_.wait(lock, [this] { return finished_ || stats_.failed || queue_.size() < options_.queue_frames; });
    if (finished_ || stats_.failed) {
      ++stats_.frames_after_failure;
      return false;
    }
    if (!result || !result->frame) {
      ++stats_.frames_after_failure;
      return false;
    }
    if (queue_.size() >= options_.queue_frames) {
      ++stats_.frames_overflowed;
      return false;
    }
    queue_.push_back(std::move(result));
    stats_.queue_depth = queue_.size();
    stats_.queue_high_water = std::max(stats_.queue_high_water, queue_.size());
  }
  work_ready_.notify_one();
  return true;
}

RecordingStats RecordingWriter::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void RecordingWriter::writerLoop() {
  for (;;) {
    std::shared_ptr<const FrameResult> next;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) {
        if (stopping_) return;
      } else {
        next = std::move(queue_.front());
        queue_.pop_front();
        stats_.queue_depth = queue_.size();
      }
    }
    room_ready_.notify_all();
    if (next) {
      Status written = writeOne(*next);
      std::lock_guard lock(mutex_);
      if (written) {
        ++stats_.frames_written;
      } else {
        // The recording stops here; what is queued is not written, and says so in the counts.
        stats_.failed = true;
        stats_.error = written.message();
        stats_.frames_after_failure += queue_.size();
        queue_.clear();
        stats_.queue_depth = 0;
      }
      stats_.bytes_written = files_->bytesWritten();
      room_ready_.notify_all();
    }
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - files_->last_manifest).count() >= options_.manifest_interval_s) {
      files_->last_manifest = now;
      bool failed = false;
      {
        std::lock_guard lock(mutex_);
        failed = stats_.failed;
      }
      (void)writeManifest(failed ? "failed" : "recording");
    }
  }
}

Status RecordingWriter::writeOne(const FrameResult& result) {
  const Frame& frame = *result.frame;
  const std::string frame_name = "frame " + std::to_string(frame.sequence);
  if (auto problem = frameProblem(frame); !problem.empty())
    return Status::error(directory_ + ": " + frame_name + " not recorded: " + problem);
  if (files_->last_sequence && frame.sequence <= *files_->last_sequence)
    return Status::error(directory_ + ": " + frame_name + " does not follow frame " +
                         std::to_string(*files_->last_sequence) + "; a recording's frame numbers must increase");
  const auto format = pixelFormatOf(frame.image);
  if (!format) return Status::error(directory_ + ": " + frame_name + ": unsupported pixel type");
  if (!files_->pixel_format) {
    files_->pixel_format = format;
    if (*format != camera_.pixel_format || frame.image.cols != camera_.width_px || frame.image.rows != camera_.height_px) {
      // camera.json states what the frames are, as the sequence format requires.
      camera_.pixel_format = *format;
      camera_.width_px = frame.image.cols;
      camera_.height_px = frame.image.rows;
      if (auto s = saveCameraModel((fs::path(directory_) / "camera.json").string(), camera_); !s) return s;
    }
  } else if (*format != *files_->pixel_format || frame.image.cols != camera_.width_px ||
             frame.image.rows != camera_.height_px) {
    return Status::error(directory_ + ": " + frame_name + " is " + toString(*format) + " " +
                         std::to_string(frame.image.cols) + "x" + std::to_string(frame.image.rows) +
                         ", the recording's earlier frames " + toString(*files_->pixel_format) + " " +
                         std::to_string(camera_.width_px) + "x" + std::to_string(camera_.height_px));
  }

  char name[32];
  std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(frame.sequence));
  const fs::path path = fs::path(directory_) / "frames" / name;
  try {
    // At the fast levels Huffman coding alone: a camera's pixel noise leaves LZ77 little to
    // match, and skipping the search roughly halves the encoding time for much the same size.
    const int strategy = options_.png_compression <= 3 ? cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY
                                                        : cv::IMWRITE_PNG_STRATEGY_DEFAULT;
    if (!cv::imencode(".png", frame.image, files_->encoded,
                      {cv::IMWRITE_PNG_COMPRESSION, options_.png_compression, cv::IMWRITE_PNG_STRATEGY, strategy}))
      return Status::error(path.string() + ": cannot encode the PNG");
  } catch (const cv::Exception& e) {
    return Status::error(path.string() + ": cannot encode the PNG: " + e.what());
  }
  if (auto s = writeFrameFile(path, files_->encoded); !s) return s;
  files_->frame_bytes += files_->encoded.size();

  // truth.csv before frames.csv: a frame that frames.csv lists always has its truth row.
  const fs::path root(directory_);
  if (frame.truth) {
    if (files_->any_frame_without_truth)
      return Status::error(directory_ + ": " + frame_name + " has ground truth but earlier frames had none");
    if (!files_->truth) {
      auto truth = TruthCsvWriter::create((root / "truth.csv").string(), uuv_, OutputMode::Streaming);
      if (!truth) return truth.status();
      files_->truth = std::move(truth).value();
    }
    if (auto s = files_->truth->write(frame.sequence, *frame.truth); !s) return s;
    if (auto s = files_->truth->flush(); !s) return s;
  } else if (files_->truth) {
    return Status::error(directory_ + ": " + frame_name + " lacks the ground truth earlier frames had");
  } else {
    files_->any_frame_without_truth = true;
  }
  // "nan" in both: the source did not know (a video file), and a replay must not pretend it did.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (auto s = files_->frames->writeRow({std::to_string(frame.sequence), exactNumber(frame.timestamp_s()),
                                         exactNumber(frame.exposure_known ? frame.exposure_us : nan),
                                         exactNumber(frame.exposure_known ? frame.gain_db : nan),
                                         std::to_string(frame.significant_bits), std::to_string(frame.timestamp_ns)});
      !s)
    return s;
  if (auto s = files_->frames->flush(); !s) return s;
  files_->last_sequence = frame.sequence;
  if (auto s = files_->results->write(result); !s) return s;
  if (auto s = files_->results->flush(); !s) return s;
  if (auto s = files_->detections->write(result, uuv_); !s) return s;
  return files_->detections->flush();
}

Status RecordingWriter::writeManifest(const std::string& status) {
  RecordingStats counts;
  {
    std::lock_guard lock(mutex_);
    counts = stats_;
  }
  QJsonObject manifest = description_;
  manifest["format"] = "docksight-recording";
  manifest["version"] = kManifestVersion;
  manifest["status"] = QString::fromStdString(status);
  manifest["started_utc"] = QString::fromStdString(started_utc_);
  manifest["updated_utc"] = QString::fromStdString(utcNow());
  QJsonObject files;
  files["camera"] = "camera.json";
  files["uuv"] = "uuv.json";
  files["frames"] = "frames.csv";
  files["results"] = "results.csv";
  files["detections"] = "detections.csv";
  if (files_ && files_->truth) files["truth"] = "truth.csv";
  if (fs::exists(fs::path(directory_) / "configuration.json")) files["configuration"] = "configuration.json";
  manifest["files"] = files;
  QJsonObject frames;
  frames["submitted"] = static_cast<double>(counts.frames_submitted);
  frames["written"] = static_cast<double>(counts.frames_written);
  frames["refused_queue_full"] = static_cast<double>(counts.frames_overflowed);
  frames["not_recorded_after_failure"] = static_cast<double>(counts.frames_after_failure);
  manifest["frames"] = frames;
  manifest["bytes_written"] = static_cast<double>(counts.bytes_written);
  manifest["queue_frames"] = static_cast<double>(options_.queue_frames);
  manifest["queue_high_water"] = static_cast<double>(counts.queue_high_water);
  manifest["png_compression"] = options_.png_compression;
  if (counts.failed) manifest["error"] = QString::fromStdString(counts.error);
  return writeJsonAtomically((fs::path(directory_) / "recording.json").string(), manifest);
}

Status RecordingWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    if (finished_ && !thread_.joinable()) return stats_.failed ? Status::error(stats_.error) : Status::ok();
    stopping_ = true;
    finished_ = true;
  }
  work_ready_.notify_one();
  room_ready_.notify_all();
  if (thread_.joinable()) thread_.join();
  // Everything was flushed row by row; commit syncs and closes each file.
  Status closed = Status::ok();
  const auto keep_first = [&closed](Status s) {
    if (closed && !s) closed = std::move(s);
  };
  keep_first(files_->frames->finish());
  if (files_->truth) keep_first(files_->truth->finish());
  keep_first(files_->results->finish());
  keep_first(files_->detections->finish());
  {
    std::lock_guard lock(mutex_);
    stats_.bytes_written = files_->bytesWritten();
    if (!stats_.failed && !closed) {
      stats_.failed = true;
      stats_.error = closed.message();
    }
  }
  const RecordingStats counts = stats();
  Status manifest = writeManifest(counts.failed ? "failed" : "complete");
  if (counts.failed) return Status::error(counts.error);
  return manifest;
}

}  // namespace docksight::core
