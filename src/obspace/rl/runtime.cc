#include "obspace/rl/runtime.h"

#include <dlfcn.h>
#include <malloc.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <atomic>

#include <cstdlib>
#include <vector>
#if defined(__x86_64__)
#include <xmmintrin.h>
#endif
#include <mutex>

namespace obspace {
namespace {

std::vector<std::function<void(int)>>& Hooks() {
  static std::vector<std::function<void(int)>> hooks;
  return hooks;
}

std::atomic<int> g_threads{1};

}  // namespace

int ConfiguredThreads() { return g_threads.load(); }

void AddRuntimeHook(std::function<void(int threads)> hook) { Hooks().push_back(std::move(hook)); }

RuntimeInfo ConfigureRuntime(int threads) {
  static std::once_flag once;
  static RuntimeInfo info;
  std::call_once(once, [&] {
    // LibTorch allocates and frees blocks > 128 KiB every update; with glibc's
    // defaults they go back to the OS each time and page-fault on reuse. Keep
    // them (tcmalloc, when linked, does this by itself).
    const bool tcmalloc = dlsym(RTLD_DEFAULT, "tc_malloc") != nullptr;
    if (tcmalloc) {
      info.allocator = "tcmalloc";
    } else {
      mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
      mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
      info.allocator = "glibc (mmap and trim thresholds raised)";
    }
    using ConfigFn = char* (*)();
    auto get_config = reinterpret_cast<ConfigFn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
    if (get_config != nullptr) {
      info.blas = std::string("OpenBLAS ") + get_config();
      info.fast_blas = true;
    } else {
      info.blas = "reference BLAS (15-30x slower matmuls: install libopenblas0)";
      spdlog::warn("the matmuls use the {}", info.blas);
    }
  });
  using SetThreadsFn = void (*)(int);
  if (auto set = reinterpret_cast<SetThreadsFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(threads);
  g_threads = threads < 1 ? 1 : threads;
  omp_set_num_threads(g_threads);  // oneDNN's products (rl/gemm.h)
  // Flush denormals to zero (FTZ/DAZ): Adam's second moments and small
  // gradients drift into the denormal range during training, where x86
  // arithmetic is many times slower. (What LibTorch's setFlushDenormal does.)
#if defined(__x86_64__)
  _mm_setcsr(_mm_getcsr() | 0x8040);
#endif
  for (const auto& hook : Hooks()) hook(threads);
  info.torch_threads = threads;
  return info;
}

}  // namespace obspace
