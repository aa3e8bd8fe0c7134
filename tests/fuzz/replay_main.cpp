// Replays files through a fuzz target without libFuzzer (the ordinary gcc builds): every file
// named, and every file under every directory named, is handed to LLVMFuzzerTestOneInput once.
// A target that crashes or aborts fails the test; a run that finds no input fails too, since a
// missing corpus would otherwise pass silently.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_target.hpp"

namespace {

bool replayFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "replay: cannot read %s\n", path.string().c_str());
    return false;
  }
  const std::vector<char> contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(contents.data()), contents.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t replayed = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path root(argv[i]);
    std::error_code error;
    if (std::filesystem::is_directory(root, error)) {
      std::vector<std::filesystem::path> files;
      for (auto it = std::filesystem::recursive_directory_iterator(root, error);
           !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
        if (it->is_regular_file(error)) files.push_back(it->path());
      }
      if (error) {
        std::fprintf(stderr, "replay: cannot list %s: %s\n", root.string().c_str(), error.message().c_str());
        return 1;
      }
      std::sort(files.begin(), files.end());  // a failure names the same file every run
      for (const auto& file : files) {
        if (!replayFile(file)) return 1;
        ++replayed;
      }
    } else {
      if (!replayFile(root)) return 1;
      ++replayed;
    }
  }
  if (replayed == 0) {
    std::fprintf(stderr, "replay: no input found\n");
    return 1;
  }
  std::printf("replay: %zu inputs, no defect\n", replayed);
  return 0;
}
