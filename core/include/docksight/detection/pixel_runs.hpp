#pragma once
// The foreground of a binary image as runs (maximal horizontal stretches of non-zero pixels),
// grouped into 8-connected regions with a union-find over the runs. The colour-contrast
// channel's clipped regions and the blob finder's components are labelled this way: a lit
// surface or an LED's halo is tens of thousands of pixels in a few hundred runs, and a
// pixel-by-pixel flood fill would spend its time on its stack.
#include <cstdint>
#include <vector>

namespace docksight::core {

class PixelRuns final {
 public:
  struct Run {
    int y = 0, begin = 0, end = 0;  // row y, columns [begin, end)
  };

  // Starts an image of `rows` rows, with no runs.
  void reset(int rows);
  // Appends the runs of row y's non-zero pixels row[0 .. width). Rows come in increasing order;
  // a row never added has no runs.
  void addRow(int y, const std::uint8_t* row, int width);
  // Joins the runs of adjacent rows that touch (8-connected). Afterwards root(i) is the first
  // run (smallest index, i.e. the region's first pixel in raster order) of run i's region.
  void join();

  const std::vector<Run>& runs() const { return runs_; }
  // The runs of row y are runs()[firstOfRow(y) .. firstOfRow(y + 1)); y in [0, rows].
  int firstOfRow(int y) const { return row_first_run_[static_cast<std::size_t>(y)]; }
  int root(int run) const { return parent_[static_cast<std::size_t>(run)]; }

 private:
  void closeRowsUpTo(int y);
  int find(int run);

  // Reused between images so that labelling allocates (almost) nothing.
  std::vector<Run> runs_;  // in raster order
  std::vector<int> row_first_run_;
  std::vector<int> parent_;
  int rows_ = 0;
  int next_row_ = 0;  // rows below this one have their first run recorded
};

}  // namespace docksight::core
