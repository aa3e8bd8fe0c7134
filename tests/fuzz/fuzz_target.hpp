#pragma once
// What every DockSight fuzz target shares. A target is one function, LLVMFuzzerTestOneInput,
// that hands arbitrary bytes to one parser. Built with clang and -fsanitize=fuzzer it is a
// libFuzzer program; in the ordinary builds the same source is linked with replay_main.cpp and
// replays its seed corpus as a CTest test, so the corpora are regression tests everywhere.
//
// A parser may refuse any input; what it must never do is crash, hang, leak, hit undefined
// behaviour, or accept an input and then produce a value that breaks its own invariants.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <QByteArray>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace docksight::fuzz {

inline QByteArray bytes(const std::uint8_t* data, std::size_t size) {
  return QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size));
}

inline std::string_view text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// An accepted input whose value breaks an invariant is a defect like a crash: abort so that
// libFuzzer keeps the input and the replay test fails.
inline void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
  }
}

}  // namespace docksight::fuzz
