// Process-wide numeric runtime settings for training: threads, BLAS, allocator.
#pragma once

#include <functional>
#include <string>

namespace obspace {

struct RuntimeInfo {
  std::string blas;   // e.g. "OpenBLAS 0.3.21 ... Haswell" or "reference BLAS (slow!)"
  bool fast_blas = false;
  int torch_threads = 1;
  std::string allocator;  // "tcmalloc" or "glibc (mallopt tuned)"
};

// Configures one trial per process: `threads` OpenBLAS and OpenMP (oneDNN)
// threads (1 by default: one trial per core), denormals flushed to zero, and every hook
// (the LibTorch backend adds its intra-op threads); reports which BLAS is
// loaded. Warns through the logger when the reference BLAS is in use.
RuntimeInfo ConfigureRuntime(int threads = 1);

// The thread count of the last ConfigureRuntime; 1 before any (the engine's
// GEMM layer sets oneDNN's OpenMP threads to it: rl/gemm.h).
int ConfiguredThreads();

// Called by every ConfigureRuntime with its thread count.
void AddRuntimeHook(std::function<void(int threads)> hook);

}  // namespace obspace
