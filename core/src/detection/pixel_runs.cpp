#include "docksight/detection/pixel_runs.hpp"

#include <algorithm>

#include "foreground_scan.hpp"

namespace docksight::core {

void PixelRuns::reset(int rows) {
  runs_.clear();
  rows_ = rows;
  next_row_ = 0;
  row_first_run_.resize(static_cast<std::size_t>(rows) + 1);
}

void PixelRuns::closeRowsUpTo(int y) {
  for (; next_row_ <= y; ++next_row_) row_first_run_[static_cast<std::size_t>(next_row_)] = static_cast<int>(runs_.size());
}

void PixelRuns::addRow(int y, const std::uint8_t* row, int width) {
  closeRowsUpTo(y);
  for (int x = detail::nextForeground(row, 0, width); x < width; x = detail::nextForeground(row, x, width)) {
    Run run;
    run.y = y;
    run.begin = x;
    while (x < width && row[x] != 0) ++x;
    run.end = x;
    runs_.push_back(run);
  }
}

int PixelRuns::find(int run) {
  while (parent_[static_cast<std::size_t>(run)] != run) {
    int& p = parent_[static_cast<std::size_t>(run)];
    p = parent_[static_cast<std::size_t>(p)];  // path halving
    run = p;
  }
  return run;
}

void PixelRuns::join() {
  closeRowsUpTo(rows_);
  parent_.resize(runs_.size());
  for (std::size_t i = 0; i < parent_.size(); ++i) parent_[i] = static_cast<int>(i);
  for (int y = 1; y < rows_; ++y) {
    int a = firstOfRow(y - 1);
    const int a_end = firstOfRow(y);
    int b = a_end;
    const int b_end = firstOfRow(y + 1);
    while (a < a_end && b < b_end) {
      const Run& above = runs_[static_cast<std::size_t>(a)];
      const Run& below = runs_[static_cast<std::size_t>(b)];
      // 8-connected: the column ranges overlap once one is grown by a pixel either side.
      if (above.begin <= below.end && below.begin <= above.end) {
        const int ra = find(a), rb = find(b);
        // The smaller index stays the root: it is the region's first run.
        if (ra != rb) parent_[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
      }
      // The run that ends first touches nothing further along the other row.
      if (above.end <= below.end) {
        ++a;
      } else {
        ++b;
      }
    }
  }
  for (std::size_t i = 0; i < parent_.size(); ++i) parent_[i] = find(static_cast<int>(i));
}

}  // namespace docksight::core
