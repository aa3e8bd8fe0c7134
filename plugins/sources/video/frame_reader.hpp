#pragma once
// One kind of input the `video` source plays: a video file or a folder of images. A reader
// decodes frames in order and says when each was taken; the source converts, stamps and paces.
#include <cstddef>
#include <string>

#include <opencv2/core/mat.hpp>

#include "docksight/status.hpp"

namespace docksight::plugins::video {

struct DecodedFrame final {
  cv::Mat image;         // as decoded: any 8/16-bit layout
  std::size_t index = 0; // in the input, from 0
  double time_s = 0.0;   // from the input's start
  std::string name;      // for messages: the file, or "PATH frame N"
};

class FrameReader {
 public:
  virtual ~FrameReader() = default;
  // The next frame, or Status EndOfStream after the last.
  virtual core::Result<DecodedFrame> read() = 0;
  // Passes over the next frame without decoding it where the input allows (start_frame);
  // EndOfStream after the last.
  virtual core::Status skip() = 0;
  // Back to the first frame (loop).
  virtual core::Status rewind() = 0;
  // The rate the timestamps follow, > 0.
  virtual double frameRateHz() const = 0;
  // Frames in the input, when known before playing it (a folder; not every video).
  virtual std::size_t knownFrameCount() const { return 0; }
};

}  // namespace docksight::plugins::video
