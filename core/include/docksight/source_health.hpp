#pragma once
// How a live source is doing: whether its device answers, and what it lost on the way. The
// host shows it (the console's health line) and turns its changes into events.
#include <cstdint>
#include <string>
#include <vector>

namespace docksight::core {

struct SourceHealth final {
  // False for a source that keeps no health (files, the simulator): only `connected` and the
  // runner's own counts mean anything then.
  bool reported = false;
  bool connected = true;
  std::uint64_t frames = 0;      // delivered by grab()
  std::uint64_t dropped = 0;     // never delivered: lost by the camera, the network or the stream
  std::uint64_t incomplete = 0;  // arrived damaged (missing packets, wrong size) and were discarded
  std::uint64_t timeouts = 0;    // grab() calls that saw no frame in time
  std::uint64_t reconnects = 0;  // times the device was reopened after a loss
  std::string last_error;        // the newest failure's message; empty while none happened
};

// Operator-readable events for what changed between two readings of one source's health
// (lost, back again); empty when nothing worth an event changed. `source` names the source.
std::vector<std::string> healthChangeEvents(const std::string& source, const SourceHealth& before,
                                            const SourceHealth& after);

// "connected, 120 frames, 3 dropped, ..." for a health line.
std::string healthSummary(const SourceHealth& health);

}  // namespace docksight::core
