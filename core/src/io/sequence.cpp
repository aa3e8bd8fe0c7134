#include "docksight/io/sequence.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

#include <opencv2/imgcodecs.hpp>

#include "docksight/io/model_files.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

std::string framePath(const std::string& directory, std::uint64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06llu.png", static_cast<unsigned long long>(index));
  return (fs::path(directory) / "frames" / name).string();
}

}  // namespace

// The pixel format an image is (mono8, mono16, bgr8, bgr16), or none for another type.
std::optional<PixelFormat> pixelFormatOf(const cv::Mat& image) {
  switch (image.type()) {
    case CV_8UC1: return PixelFormat::Mono8;
    case CV_16UC1: return PixelFormat::Mono16;
    case CV_8UC3: return PixelFormat::Bgr8;
    case CV_16UC3: return PixelFormat::Bgr16;
    default: return std::nullopt;
  }
}

SequenceWriter::~SequenceWriter() = default;

Result<std::unique_ptr<SequenceWriter>> SequenceWriter::create(const std::string& directory, const CameraModel& camera,
                                                               const UuvModel& uuv, bool into_non_empty_directory) {
  std::error_code error;
  const fs::file_status status = fs::status(directory, error);
  if (error && error != std::errc::no_such_file_or_directory)
    return Status::error(directory + ": cannot use: " + error.message());
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) return Status::error(directory + ": exists and is not a directory");
    const fs::file_status frames_csv = fs::status(fs::path(directory) / "frames.csv", error);
    if (fs::exists(frames_csv))
      return Status::error(directory + ": already holds a sequence (frames.csv); choose a new directory");
    const bool empty = fs::is_empty(directory, error);
    if (error) return Status::error(directory + ": cannot read: " + error.message());
    if (!empty && !into_non_empty_directory)
      return Status::error(directory + ": is not empty and holds no sequence; choose a new directory (or --force to "
                           "write into it)");
  }
  error.clear();
  fs::create_directories(fs::path(directory) / "frames", error);
  if (error) return Status::error(directory + ": cannot create: " + error.message());
  if (auto s = saveCameraModel((fs::path(directory) / "camera.json").string(), camera); !s) return s;
  if (auto s = saveUuvModel((fs::path(directory) / "uuv.json").string(), uuv); !s) return s;
  std::unique_ptr<SequenceWriter> writer(new SequenceWriter());
  writer->directory_ = directory;
  writer->camera_ = camera;
  writer->uuv_ = uuv;
  auto frames = CsvWriter::create((fs::path(directory) / "frames.csv").string(),
                                  {"frame", "timestamp_s", "exposure_us", "gain_db", "significant_bits"});
  if (!frames) return frames.status();
  writer->frames_csv_ = std::move(frames).value();
  return writer;
}

Status SequenceWriter::write(const Frame& frame) {
  if (auto problem = frameProblem(frame); !problem.empty())
    return Status::error(directory_ + ": frame " + std::to_string(frame.sequence) + " not written: " + problem);
  const std::uint64_t index = frames_written_;
  // camera.json says what the frames are: set from the first, held to by the others.
  const auto format = pixelFormatOf(frame.image);
  if (!format) return Status::error(directory_ + ": frame " + std::to_string(frame.sequence) + ": unsupported pixel type");
  if (index == 0 && *format != camera_.pixel_format) {
    camera_.pixel_format = *format;
    if (auto s = saveCameraModel((fs::path(directory_) / "camera.json").string(), camera_); !s) return s;
  } else if (*format != camera_.pixel_format) {
    return Status::error(directory_ + ": frame " + std::to_string(index) + " is " + toString(*format) +
                         ", the earlier frames " + toString(camera_.pixel_format));
  }
  const std::string path = framePath(directory_, index);
  try {
    if (!cv::imwrite(path, frame.image)) return Status::error(path + ": cannot write the PNG");
  } catch (const cv::Exception& e) {
    return Status::error(path + ": cannot write the PNG: " + e.what());
  }
  if (auto s = frames_csv_->writeRow({std::to_string(index), formatNumber(frame.timestamp_s(), 9),
                                      formatNumber(frame.exposure_us, 3), formatNumber(frame.gain_db, 3),
                                      std::to_string(frame.significant_bits)});
      !s)
    return s;
  if (frame.truth) {
    if (!truth_csv_) {
      if (index != 0) return Status::error(directory_ + ": frame " + std::to_string(index) +
                                           " has ground truth but earlier frames had none");
      auto truth = TruthCsvWriter::create((fs::path(directory_) / "truth.csv").string(), uuv_);
      if (!truth) return truth.status();
      truth_csv_ = std::move(truth).value();
    }
    if (auto s = truth_csv_->write(index, *frame.truth); !s) return s;
  } else if (truth_csv_) {
    return Status::error(directory_ + ": frame " + std::to_string(index) + " lacks the ground truth earlier frames had");
  }
  ++frames_written_;
  return Status::ok();
}

Status SequenceWriter::finish() {
  if (truth_csv_)
    if (auto s = truth_csv_->finish(); !s) return s;
  return frames_csv_->finish();
  return Status::ok();
}

bool isSequenceFile(const std::string& directory, const std::string& path) {
  std::error_code error;
  const fs::path root = fs::weakly_canonical(directory, error);
  if (error) return false;
  const fs::path file = fs::weakly_canonical(path, error);
  if (error) return false;
  if (file.parent_path() == root) {
    const std::string name = file.filename().string();
    return name == "camera.json" || name == "uuv.json" || name == "frames.csv" || name == "truth.csv" ||
           name == "truth-camera.json" || name == "truth-uuv.json" || name == "error-budget.json";
  }
  for (fs::path up = file.parent_path(); !up.empty() && up != up.root_path(); up = up.parent_path())
    if (up == root / "frames") return true;
  return false;
}

Result<std::vector<SequenceFrameInfo>> framesFromCsv(const CsvTable& table, const std::string& context) {
  const int frame_col = table.columnIndex("frame"), time_col = table.columnIndex("timestamp_s"),
            exposure_col = table.columnIndex("exposure_us"), gain_col = table.columnIndex("gain_db"),
            bits_col = table.columnIndex("significant_bits"), ns_col = table.columnIndex("timestamp_ns");
  for (auto [name, col] : {std::pair{"frame", frame_col}, {"timestamp_s", time_col}, {"exposure_us", exposure_col},
                           {"gain_db", gain_col}})
    if (col < 0) return Status::error(context + ": missing column '" + std::string(name) + "'");
  std::vector<SequenceFrameInfo> frames;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    SequenceFrameInfo info;
    const auto frame = parseCsvNumber(row[static_cast<std::size_t>(frame_col)]);
    const auto time = parseCsvNumber(row[static_cast<std::size_t>(time_col)]);
    const std::string& exposure_text = row[static_cast<std::size_t>(exposure_col)];
    const std::string& gain_text = row[static_cast<std::size_t>(gain_col)];
    // A frame whose source did not know its exposure (a video file) says so with "nan" in both.
    info.exposure_known = !(exposure_text == "nan" && gain_text == "nan");
    const auto exposure = info.exposure_known ? parseCsvNumber(exposure_text) : std::optional<double>(0.0);
    const auto gain = info.exposure_known ? parseCsvNumber(gain_text) : std::optional<double>(0.0);
    const std::string row_name = context + ": row " + std::to_string(r + 1);
    if (!frame || !time || !exposure || !gain) return Status::error(row_name + " has an invalid number");
    if (*frame < 0 || std::floor(*frame) != *frame || *frame > kMaxFrameNumber)
      return Status::error(row_name + ": 'frame' must be a whole number from 0 to " + shortNumber(kMaxFrameNumber));
    if (*time < 0.0 || *time > kMaxTimestamp_s)
      return Status::error(row_name + ": 'timestamp_s' " + shortNumber(*time) + " is outside 0.." +
                           shortNumber(kMaxTimestamp_s) + " s");
    if (!frames.empty() && *time < frames.back().timestamp_s)
      return Status::error(row_name + ": 'timestamp_s' goes back in time (" + shortNumber(*time) + " after " +
                           shortNumber(frames.back().timestamp_s) + ")");
    if (*exposure < 0.0 || *exposure > kMaxExposure_us)
      return Status::error(row_name + ": 'exposure_us' " + shortNumber(*exposure) + " is outside 0.." +
                           shortNumber(kMaxExposure_us) + " us");
    if (*gain < kMinGain_db || *gain > kMaxGain_db)
      return Status::error(row_name + ": 'gain_db' " + shortNumber(*gain) + " is outside " +
                           shortNumber(kMinGain_db) + ".." + shortNumber(kMaxGain_db) + " dB");
    info.frame = static_cast<std::uint64_t>(*frame);
    info.timestamp_s = *time;
    info.exposure_us = *exposure;
    info.gain_db = *gain;
    if (bits_col >= 0) {
      const auto bits = parseCsvNumber(row[static_cast<std::size_t>(bits_col)]);
      if (!bits || *bits < 1 || *bits > 16 || std::floor(*bits) != *bits)
        return Status::error(context + ": row " + std::to_string(r + 1) + ": 'significant_bits' must be 1..16");
      info.significant_bits = static_cast<int>(*bits);
    }
    if (ns_col >= 0) {
      const std::string& text = row[static_cast<std::size_t>(ns_col)];
      std::int64_t ns = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), ns);
      if (error != std::errc() || end != text.data() + text.size() || ns < 0)
        return Status::error(row_name + ": 'timestamp_ns' must be a whole number of nanoseconds");
      if (std::fabs(static_cast<double>(ns) * 1e-9 - info.timestamp_s) > 1e-3 * std::max(1.0, info.timestamp_s) + 1e-6)
        return Status::error(row_name + ": 'timestamp_ns' and 'timestamp_s' disagree");
      if (!frames.empty() && frames.back().timestamp_ns && ns < *frames.back().timestamp_ns)
        return Status::error(row_name + ": 'timestamp_ns' goes back in time");
      info.timestamp_ns = ns;
    }
    if (!frames.empty() && info.frame <= frames.back().frame)
      return Status::error(context + ": row " + std::to_string(r + 1) + ": frame numbers must increase");
    frames.push_back(info);
  }
  return frames;
}

Result<cv::Mat> decodeFrameImage(std::span<const std::uint8_t> encoded, const std::string& context,
                                 std::optional<cv::Size> expected_size) {
  // The PNG signature, then the IHDR chunk: length, "IHDR", width and height (big-endian).
  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (encoded.size() < 33 || !std::equal(std::begin(kSignature), std::end(kSignature), encoded.begin()) ||
      !std::equal(encoded.begin() + 12, encoded.begin() + 16, "IHDR"))
    return Status::error(context + ": not a PNG image");
  const auto big_endian = [&encoded](std::size_t at) {
    return (std::uint32_t{encoded[at]} << 24) | (std::uint32_t{encoded[at + 1]} << 16) |
           (std::uint32_t{encoded[at + 2]} << 8) | std::uint32_t{encoded[at + 3]};
  };
  const std::uint32_t width = big_endian(16);
  const std::uint32_t height = big_endian(20);
  if (static_cast<double>(width) * static_cast<double>(height) > kMaxImagePixels || width == 0 || height == 0)
    return Status::error(context + ": the PNG claims " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels, more than DockSight handles");
  if (expected_size && (static_cast<int>(width) != expected_size->width || static_cast<int>(height) != expected_size->height))
    return Status::error(context + ": image is " + std::to_string(width) + "x" + std::to_string(height) +
                         ", camera.json says " + std::to_string(expected_size->width) + "x" +
                         std::to_string(expected_size->height));
  cv::Mat image;
  try {
    const cv::Mat bytes(1, static_cast<int>(encoded.size()), CV_8UC1, const_cast<std::uint8_t*>(encoded.data()));
    if (!encoded.empty()) image = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return Status::error(context + ": cannot decode: " + e.what());
  }
  if (image.empty()) return Status::error(context + ": missing or not a readable image");
  if (image.type() == CV_8UC4 || image.type() == CV_16UC4) return Status::error(context + ": images with alpha are not supported");
  return image;
}

Result<std::unique_ptr<SequenceReader>> SequenceReader::open(const std::string& directory) {
  std::error_code error;
  const bool is_directory = fs::is_directory(directory, error);
  if (error) return Status::error(directory + ": cannot open: " + error.message());
  if (!is_directory) return Status::error(directory + ": not a directory");
  std::unique_ptr<SequenceReader> reader(new SequenceReader());
  reader->directory_ = directory;
  auto camera = loadCameraModel((fs::path(directory) / "camera.json").string());
  if (!camera) return camera.status();
  reader->camera_ = camera.value();
  auto uuv = loadUuvModel((fs::path(directory) / "uuv.json").string());
  if (!uuv) return uuv.status();
  reader->uuv_ = uuv.value();

  const std::string frames_path = (fs::path(directory) / "frames.csv").string();
  auto table = readCsv(frames_path);
  if (!table) return table.status();
  auto frames = framesFromCsv(table.value(), frames_path);
  if (!frames) return frames.status();
  reader->frames_ = std::move(frames).value();
  const std::string truth_path = (fs::path(directory) / "truth.csv").string();
  const bool has_truth = fs::exists(truth_path, error);
  if (error) return Status::error(truth_path + ": cannot open: " + error.message());
  if (has_truth) {
    auto truth = readTruthCsv(truth_path, reader->uuv_);
    if (!truth) return truth.status();
    std::map<std::uint64_t, GroundTruth> by_frame;
    for (auto& [frame, t] : truth.value())
      if (!by_frame.emplace(frame, std::move(t)).second)
        return Status::error(truth_path + ": frame " + std::to_string(frame) + " has two rows");
    for (const auto& info : reader->frames_) {
      const auto it = by_frame.find(info.frame);
      if (it == by_frame.end())
        return Status::error(truth_path + ": no row for frame " + std::to_string(info.frame) + " of frames.csv");
      reader->truth_.push_back(std::make_shared<const GroundTruth>(it->second));
    }
  }
  return reader;
}

Result<FramePtr> SequenceReader::read(std::size_t index) const {
  if (index >= frames_.size()) return Status::endOfStream();
  const SequenceFrameInfo& info = frames_[index];
  const std::string path = framePath(directory_, info.frame);
  std::ifstream file(path, std::ios::binary);
  if (!file) return Status::error(path + ": missing or not readable");
  const std::vector<std::uint8_t> encoded((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) return Status::error(path + ": cannot read");
  auto decoded = decodeFrameImage(encoded, path, cv::Size(camera_.width_px, camera_.height_px));
  if (!decoded) return decoded.status();
  const cv::Mat image = std::move(decoded).value();
  const auto format = pixelFormatOf(image);
  if (!format || *format != camera_.pixel_format)
    return Status::error(path + ": the image is " + (format ? toString(*format) : std::string("of another type")) +
                         ", camera.json says " + toString(camera_.pixel_format));
  const int depth_bits = image.depth() == CV_16U ? 16 : 8;
  if (info.significant_bits > depth_bits)
    return Status::error(path + ": frames.csv gives " + std::to_string(info.significant_bits) +
                         " significant bits for a " + std::to_string(depth_bits) + "-bit image");
  if (info.significant_bits > 0 && info.significant_bits < depth_bits) {
    double largest = 0.0;
    cv::minMaxLoc(image.reshape(1), nullptr, &largest);
    const double full_scale = std::ldexp(1.0, info.significant_bits) - 1.0;
    if (largest > full_scale)
      return Status::error(path + ": holds the value " + formatNumber(largest, 0) + ", above the " +
                           formatNumber(full_scale, 0) + " that frames.csv's " + std::to_string(info.significant_bits) +
                           " significant bits allow");
  }
  auto frame = std::make_shared<Frame>();
  frame->image = image;
  frame->sequence = info.frame;
  frame->timestamp_ns = info.timestamp_ns ? *info.timestamp_ns : static_cast<std::int64_t>(std::llround(info.timestamp_s * 1e9));
  frame->exposure_us = info.exposure_us;
  frame->gain_db = info.gain_db;
  frame->exposure_known = info.exposure_known;
  frame->camera_id = directory_;
  frame->significant_bits = info.significant_bits > 0 ? info.significant_bits : depth_bits;
  if (!truth_.empty()) frame->truth = truth_[index];
  if (auto problem = frameProblem(*frame); !problem.empty()) return Status::error(path + ": " + problem);
  return FramePtr(std::move(frame));
}

}  // namespace docksight::core
