// A frame file of a sequence (PNG, 8- or 16-bit, mono or colour). The first byte chooses
// whether a camera's size is expected, as the sequence reader does once it has camera.json;
// the rest is the file. An accepted image is within the pixel limit, of a depth and channel
// count the pipeline handles, and of the expected size when one was given.
#include <optional>
#include <span>

#include <opencv2/core.hpp>

#include "docksight/camera_model.hpp"
#include "docksight/io/sequence.hpp"
#include "fuzz_target.hpp"

using namespace docksight;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool expect_size = (data[0] & 1) != 0;
  // Small sizes, so that the fuzzer can reach them with mutated headers.
  const std::optional<cv::Size> expected =
      expect_size ? std::optional<cv::Size>(cv::Size(1 + (data[0] >> 4), 1 + ((data[0] >> 1) & 7))) : std::nullopt;
  auto image = core::decodeFrameImage(std::span<const std::uint8_t>(data + 1, size - 1), "frame.png", expected);
  if (!image) return 0;
  const cv::Mat& mat = image.value();
  fuzz::require(!mat.empty(), "an accepted frame has pixels");
  fuzz::require(double(mat.cols) * double(mat.rows) <= core::kMaxImagePixels, "an accepted frame is within the limit");
  fuzz::require(mat.depth() == CV_8U || mat.depth() == CV_16U, "an accepted frame is 8- or 16-bit");
  fuzz::require(mat.channels() == 1 || mat.channels() == 3, "an accepted frame is mono or three-channel");
  if (expected) fuzz::require(mat.size() == *expected, "an accepted frame has the camera's size");
  return 0;
}
