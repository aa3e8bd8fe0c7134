#pragma once
// What the video overlay draws and in which colours.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <QColor>

namespace docksight::ui {

struct OverlayLayers final {
  bool detections = true;
  bool candidates = false;
  bool identities = true;
  bool regions = true;
  bool tracks = true;
  bool model = true;
  bool truth = false;
};

// How each detector's detections are drawn: in its plugin's colour hint (the report's figures
// show threshold detections green and gradient ones yellow), and, for a detection several
// detectors found, one ring per detector in the pipeline's order, innermost first. A detector
// without a colour gets one of a few distinct others.
class DetectorStyles final {
 public:
  // In pipeline order; an invalid colour: the next of the fallback palette.
  void add(const std::string& detector_id, QColor colour);
  QColor colourOf(const std::string& detector_id) const;
  // Position in the pipeline's order; detectors not added come last.
  std::size_t rankOf(const std::string& detector_id) const;
  // A detection no detector claimed.
  static QColor unattributed();

 private:
  std::vector<std::pair<std::string, QColor>> styles_;
  std::size_t fallbacks_used_ = 0;
};

}  // namespace docksight::ui
