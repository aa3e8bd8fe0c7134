#pragma once
// DOCKSIGHT_ROW_KERNEL marks a pixel-row kernel for per-CPU dispatch: one clone per instruction
// set, chosen by the dynamic loader (GNU ifunc). Elsewhere, or in a source file built without
// DOCKSIGHT_CPU_DISPATCH (the CMake option sets it per kernel file), the kernel compiles once
// for the baseline.
#if defined(DOCKSIGHT_CPU_DISPATCH) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && \
    defined(__linux__)
#define DOCKSIGHT_ROW_KERNEL __attribute__((target_clones("avx2", "default")))
#else
#define DOCKSIGHT_ROW_KERNEL
#endif
