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

// Configures one trial per process: `threads` OpenBLAS threads (1 by
// default: one trial per core), denormals flushed to zero, and every hook
// (the LibTorch backend adds its intra-op threads); reports which BLAS is
// loaded. Warns through the logger when the reference BLAS is in use.
RuntimeInfo ConfigureRuntime(int threads = 1);

// Called by every ConfigureRuntime with its thread count.
void AddRuntimeHook(std::function<void(int threads)> hook);

}  // namespace obspace
