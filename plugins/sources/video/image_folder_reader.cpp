#include "image_folder_reader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "natural_order.hpp"
#include "pixel_conversion.hpp"

namespace docksight::plugins::video {

using core::Status;

namespace {

bool isFrameFile(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png" || extension == ".tif" || extension == ".tiff";
}

}  // namespace

core::Result<std::unique_ptr<ImageFolderReader>> ImageFolderReader::open(const std::string& folder, double rate_hz) {
  namespace fs = std::filesystem;
  std::error_code error;
  std::vector<fs::path> found;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    std::error_code type_error;
    if (it->is_regular_file(type_error) && isFrameFile(it->path())) found.push_back(it->path());
  }
  if (error) return Status::error(folder + ": cannot be listed: " + error.message());
  if (found.empty()) return Status::error(folder + ": holds no PNG or TIFF frames (*.png, *.tif, *.tiff)");
  std::sort(found.begin(), found.end(), [](const fs::path& a, const fs::path& b) {
    return naturalLess(a.filename().string(), b.filename().string());
  });
  std::vector<std::string> files;
  files.reserve(found.size());
  for (const auto& path : found) files.push_back(path.string());
  return std::unique_ptr<ImageFolderReader>(new ImageFolderReader(std::move(files), rate_hz));
}

core::Result<DecodedFrame> ImageFolderReader::read() {
  if (next_index_ >= files_.size()) return Status::endOfStream();
  DecodedFrame frame;
  frame.index = next_index_;
  frame.name = files_[next_index_];
  frame.time_s = static_cast<double>(frame.index) / rate_hz_;
  try {
    frame.image = cv::imread(frame.name, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    return Status::error(frame.name + ": cannot be read as an image: " + e.what());
  }
  if (frame.image.empty()) return Status::error(frame.name + ": not a readable PNG or TIFF image");
  if (first_type_ < 0) {
    first_name_ = frame.name;
    first_size_ = frame.image.size();
    first_type_ = frame.image.type();
    first_description_ = describeImage(frame.image);
  } else if (frame.image.size() != first_size_ || frame.image.type() != first_type_) {
    return Status::error(frame.name + ": " + describeImage(frame.image) + ", but the first frame (" + first_name_ +
                         ") is " + first_description_ +
                         ": every frame of a folder must have the first one's size and type");
  }
  ++next_index_;
  return frame;
}

Status ImageFolderReader::skip() {
  if (next_index_ >= files_.size()) return Status::endOfStream();
  ++next_index_;
  return Status::ok();
}

Status ImageFolderReader::rewind() {
  next_index_ = 0;
  return Status::ok();
}

}  // namespace docksight::plugins::video
