// Which exposure a frame from a GenICam camera was taken at. An exposure written to the camera
// does not apply to the frames already exposed: those queued in the stream, the one on the wire
// and (on a camera that exposes while it reads out) the one being exposed. Labelling them with
// the new value would tell the tracker its command had settled when the image it looks at is
// still the old one, and its exposure search would overshoot.
//
// A change is taken to apply to frames whose first packet arrives at least one guard after the
// write: the longest recent interval between frames plus the exposure in force before it. A
// frame in that window is labelled with the earlier value (the tracker then waits one frame
// more, which costs little; the opposite error makes it act on a stale image).
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

namespace docksight::plugins::aravis {

class ExposureTimeline {
 public:
  // A new stream at `exposure_us`: every frame from here on was taken at it. `nominal_interval_ns`
  // (0 when the camera does not say its frame rate) stands for the frame interval until frames
  // have been seen.
  void reset(double exposure_us, std::int64_t nominal_interval_ns);

  // `exposure_us` was written to the camera at `written_ns` (the clock of the frames' arrival
  // times).
  void noteChange(std::int64_t written_ns, double exposure_us);

  // The exposure of the frame whose first packet arrived at `received_ns`; frames are given in
  // the order they arrived.
  double exposureForFrame(std::int64_t received_ns);

  // The exposure the camera was last told (what later frames will be taken at).
  double latestUs() const { return changes_.empty() ? current_us_ : changes_.back().exposure_us; }

 private:
  struct Change {
    std::int64_t effective_ns;
    double exposure_us;
  };
  std::int64_t longestRecentIntervalNs() const;

  double current_us_ = 0.0;
  std::int64_t nominal_interval_ns_ = 0;
  std::deque<Change> changes_;
  std::deque<std::int64_t> intervals_ns_;
  std::optional<std::int64_t> last_received_ns_;  // the latest arrival seen on this stream
};

}  // namespace docksight::plugins::aravis
