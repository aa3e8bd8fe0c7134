#include "docksight/io/sequence.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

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

SequenceWriter::~SequenceWriter() = default;

Result<std::unique_ptr<SequenceWriter>> SequenceWriter::create(const std::string& directory, const CameraModel& camera,
                                                               const UuvModel& uuv) {
  std::error_code error;
  if (fs::exists(fs::path(directory) / "frames.csv"))
    return Status::error(directory + ": already holds a sequence (frames.csv); choose a new directory");
  fs::create_directories(fs::path(directory) / "frames", error);
  if (error) return Status::error(directory + ": cannot create: " + error.message());
  if (auto s = saveCameraModel((fs::path(directory) / "camera.json").string(), camera); !s) return s;
  if (auto s = saveUuvModel((fs::path(directory) / "uuv.json").string(), uuv); !s) return s;
  std::unique_ptr<SequenceWriter> writer(new SequenceWriter());
  writer->directory_ = directory;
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
  if (auto s = frames_csv_->flush(); !s) return s;
  if (truth_csv_) return truth_csv_->flush();
  return Status::ok();
}

Result<std::vector<SequenceFrameInfo>> framesFromCsv(const CsvTable& table, const std::string& context) {
  const int frame_col = table.columnIndex("frame"), time_col = table.columnIndex("timestamp_s"),
            exposure_col = table.columnIndex("exposure_us"), gain_col = table.columnIndex("gain_db"),
            bits_col = table.columnIndex("significant_bits");
  for (auto [name, col] : {std::pair{"frame", frame_col}, {"timestamp_s", time_col}, {"exposure_us", exposure_col},
                           {"gain_db", gain_col}})
    if (col < 0) return Status::error(context + ": missing column '" + std::string(name) + "'");
  std::vector<SequenceFrameInfo> frames;
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const auto& row = table.rows[r];
    SequenceFrameInfo info;
    const auto frame = parseCsvNumber(row[static_cast<std::size_t>(frame_col)]);
    const auto time = parseCsvNumber(row[static_cast<std::size_t>(time_col)]);
    const auto exposure = parseCsvNumber(row[static_cast<std::size_t>(exposure_col)]);
    const auto gain = parseCsvNumber(row[static_cast<std::size_t>(gain_col)]);
    if (!frame || !time || !exposure || !gain || *frame < 0 || std::floor(*frame) != *frame || *exposure < 0)
      return Status::error(context + ": row " + std::to_string(r + 1) + " has an invalid number");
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
    if (!frames.empty() && info.frame <= frames.back().frame)
      return Status::error(context + ": row " + std::to_string(r + 1) + ": frame numbers must increase");
    frames.push_back(info);
  }
  return frames;
}

Result<cv::Mat> decodeFrameImage(std::span<const std::uint8_t> encoded, const std::string& context) {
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
  if (!fs::is_directory(directory)) return Status::error(directory + ": not a directory");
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
  if (fs::exists(truth_path)) {
    auto truth = readTruthCsv(truth_path, reader->uuv_);
    if (!truth) return truth.status();
    std::map<std::uint64_t, GroundTruth> by_frame;
    for (auto& [frame, t] : truth.value()) by_frame.emplace(frame, std::move(t));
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
  auto decoded = decodeFrameImage(encoded, path);
  if (!decoded) return decoded.status();
  const cv::Mat image = std::move(decoded).value();
  if (image.cols != camera_.width_px || image.rows != camera_.height_px)
    return Status::error(path + ": image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                         ", camera.json says " + std::to_string(camera_.width_px) + "x" +
                         std::to_string(camera_.height_px));
  auto frame = std::make_shared<Frame>();
  frame->image = image;
  frame->sequence = info.frame;
  frame->timestamp_ns = static_cast<std::int64_t>(std::llround(info.timestamp_s * 1e9));
  frame->exposure_us = info.exposure_us;
  frame->gain_db = info.gain_db;
  frame->camera_id = directory_;
  const int depth_bits = image.depth() == CV_16U ? 16 : 8;
  frame->significant_bits = info.significant_bits > 0 ? std::min(info.significant_bits, depth_bits) : depth_bits;
  if (!truth_.empty()) frame->truth = truth_[index];
  if (auto problem = frameProblem(*frame); !problem.empty()) return Status::error(path + ": " + problem);
  return FramePtr(std::move(frame));
}

}  // namespace docksight::core
