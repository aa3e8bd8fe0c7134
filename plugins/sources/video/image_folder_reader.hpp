#pragma once
// Frames stored as PNG or TIFF files in one folder (no frames.csv: that is a sequence
// directory), played in natural name order at a given rate. Every frame must have the first
// one's size and type.
#include <memory>
#include <string>
#include <vector>

#include "frame_reader.hpp"

namespace docksight::plugins::video {

class ImageFolderReader final : public FrameReader {
 public:
  static core::Result<std::unique_ptr<ImageFolderReader>> open(const std::string& folder, double rate_hz);

  core::Result<DecodedFrame> read() override;
  core::Status skip() override;
  core::Status rewind() override;
  double frameRateHz() const override { return rate_hz_; }
  std::size_t knownFrameCount() const override { return files_.size(); }

  const std::vector<std::string>& files() const { return files_; }

 private:
  ImageFolderReader(std::vector<std::string> files, double rate_hz) : files_(std::move(files)), rate_hz_(rate_hz) {}

  std::vector<std::string> files_;  // full paths, in play order
  double rate_hz_;
  std::size_t next_index_ = 0;
  // The first frame read: the size and type every other frame must have.
  std::string first_name_;
  cv::Size first_size_;
  int first_type_ = -1;
  std::string first_description_;
};

}  // namespace docksight::plugins::video
