#pragma once
// File names in the order a person numbering frames means: runs of digits compare as numbers,
// so frame2 comes before frame10 (and frame002 beside frame2).
#include <string>

namespace docksight::plugins::video {

// True when `a` sorts before `b` in natural order. Letters compare case-insensitively; names
// equal that way fall back to plain byte order so that the order is total.
bool naturalLess(const std::string& a, const std::string& b);

}  // namespace docksight::plugins::video
