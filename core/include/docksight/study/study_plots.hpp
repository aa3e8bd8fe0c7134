#pragma once
// The error model's plots: per condition, plots/condition-NN.png (NN as error_model.json's
// conditions[].index) with the standard deviation (top, with its 95 % interval) and the bias
// (bottom) of the range error in % of range against true range, one line per LED count.
// Drawn with OpenCV's imgproc and written with imgcodecs.
#include <cstddef>
#include <string>

#include "docksight/status.hpp"
#include "docksight/study/error_model.hpp"

namespace docksight::core {

// Writes one PNG per condition into `directory` (created); returns how many.
Result<std::size_t> writeErrorModelPlots(const ErrorModel& model, const std::string& directory);

}  // namespace docksight::core
