#include "docksight/calibration/checkerboard_views.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

#include "docksight/calibration/checkerboard_corners.hpp"
#include "docksight/io/sequence.hpp"

namespace docksight::core {

namespace fs = std::filesystem;

namespace {

bool isStillImage(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  return extension == ".png" || extension == ".tif" || extension == ".tiff";
}

// Adds one frame's result; fails when the frame differs in size from the first.
Status take(CheckerboardFrames& frames, const std::string& name, const cv::Mat& image, int significant_bits,
            const CheckerboardPattern& pattern) {
  if (frames.frames_read == 0) {
    frames.width_px = image.cols;
    frames.height_px = image.rows;
    if (auto format = pixelFormatOf(image)) frames.pixel_format = *format;
  } else if (image.cols != frames.width_px || image.rows != frames.height_px) {
    return Status::error(name + ": " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                         ", the first frame was " + std::to_string(frames.width_px) + "x" +
                         std::to_string(frames.height_px));
  }
  ++frames.frames_read;
  auto corners = findCheckerboardCorners(image, significant_bits, pattern);
  if (!corners) return Status::error(name + ": " + corners.error());
  if (corners.value()) frames.views.push_back({name, std::move(*corners.value())});
  else frames.without_board.push_back(name);
  return Status::ok();
}

}  // namespace

Result<CheckerboardFrames> findCheckerboards(const std::string& directory, const CheckerboardPattern& pattern,
                                             const std::function<bool(std::size_t, std::size_t)>& progress) {
  if (auto why = pattern.validate()) return Status::error("checkerboard: " + *why);
  std::error_code error;
  if (!fs::is_directory(directory, error)) return Status::error(directory + ": not a directory");
  CheckerboardFrames frames;
  if (fs::exists(fs::path(directory) / "frames.csv", error)) {
    auto sequence = SequenceReader::open(directory);
    if (!sequence) return sequence.status();
    frames.camera = sequence.value()->camera();
    const std::size_t total = sequence.value()->frameCount();
    for (std::size_t i = 0; i < total; ++i) {
      auto frame = sequence.value()->read(i);
      if (!frame) return frame.status();
      const std::string name = "frame " + std::to_string(frame.value()->sequence);
      if (Status taken = take(frames, name, frame.value()->image, frame.value()->significant_bits, pattern); !taken)
        return Status::error(directory + ": " + taken.message());
      if (progress && !progress(i + 1, total)) break;
    }
    return frames;
  }
  std::vector<fs::path> images;
  for (const auto& entry : fs::directory_iterator(directory, error))
    if (entry.is_regular_file(error) && isStillImage(entry.path())) images.push_back(entry.path());
  if (error) return Status::error(directory + ": cannot be listed: " + error.message());
  if (images.empty())
    return Status::error(directory + ": neither a sequence (frames.csv) nor a folder of PNG or TIFF images");
  std::sort(images.begin(), images.end());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const cv::Mat image = cv::imread(images[i].string(), cv::IMREAD_UNCHANGED);
    if (image.empty()) return Status::error(images[i].string() + ": cannot be read as an image");
    if (!pixelFormatOf(image)) return Status::error(images[i].string() + ": neither mono8, mono16 nor bgr8");
    const int bits = image.depth() == CV_16U ? 16 : 8;
    if (Status taken = take(frames, images[i].filename().string(), image, bits, pattern); !taken)
      return Status::error(directory + ": " + taken.message());
    if (progress && !progress(i + 1, images.size())) break;
  }
  return frames;
}

}  // namespace docksight::core
