#pragma once
// The console's per-second line on stdout (--summary): where the tracker is and the pose.
#include <string>

#include "docksight/frame_result.hpp"
#include "docksight/pipeline/pipeline_runner.hpp"

namespace docksight::ui {

// "t=  12.00 s  Tracking      5 LEDs  range   7.41 m  bearing  -1.20  elevation   0.40  roll ... deg
//  exposure 1200 us  fps 25.0/25.0/25.0 (acquired/processed/view)  dropped 0"
std::string summaryLine(const core::FrameResult& result, const core::RunnerCounters& counters, double view_fps);

}  // namespace docksight::ui
