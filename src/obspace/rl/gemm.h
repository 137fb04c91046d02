// The one GEMM layer of the fused SAC engine: C = op(A) op(B), row-major, as
// cblas_sgemm with alpha 1 and beta 0, on one of two kernels:
//   openblas  cblas_sgemm (the engine's kernel until 2026-12-19; its numbers
//             are those of every committed run)
//   onednn    oneDNN matmul primitives, created once per shape and reused; the
//             kernel is what oneDNN picks for this CPU (brgemm on AVX-512,
//             AMX where the CPU has it), whatever OPENBLAS_CORETYPE says.
// and one of two precisions (onednn only):
//   fp32      fp32 inputs, fp32 accumulation
//   bf16      bf16 inputs (A and B rounded to nearest even), fp32
//             accumulation and fp32 output; the caller keeps fp32 master
//             weights and does its elementwise work in fp32. Only on a CPU
//             with bf16 dot-product units (AVX512-BF16 or AMX-BF16): never
//             emulated.
// Threads: oneDNN's OpenMP runtime is set to `threads`, by default the
// trial's (ConfiguredThreads, rl/runtime.h: 1, one trial per core, unless
// the config's `threads` says otherwise, as for OpenBLAS).
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "obspace/rl/step_profile.h"

namespace obspace {

enum class GemmKernel { kOpenBlas, kOneDnn };
enum class GemmPrecision { kFp32, kBf16 };

// "openblas" | "onednn"; "fp32" | "bf16". Parse* throw std::invalid_argument
// naming the value and the valid ones.
std::string GemmKernelName(GemmKernel k);
std::string GemmPrecisionName(GemmPrecision p);
GemmKernel ParseGemmKernel(const std::string& text);
GemmPrecision ParseGemmPrecision(const std::string& text);

// The CPU's bf16 matrix units as oneDNN can use them: "amx_bf16",
// "avx512_bf16" or "" (none), read from cpuid.
std::string CpuBf16Units();
// What the CPU has, in words, for the error that refuses bf16 ("AVX-512
// without AVX512-BF16 or AMX", "AVX2 only", ...).
std::string CpuMatrixUnits();
// Throws std::invalid_argument, one line naming what the CPU has, when it
// has no bf16 units (sac.precision=bf16 is refused, never emulated).
void RequireBf16Units();

// The provenance of a run's matmuls on this CPU: "" for the kernels of runs
// before 2026-12-19 (the torch backend, the fused one on OpenBLAS fp32),
// else "GEMM <kernel> <precision> <isa>" ("GEMM onednn bf16
// brg:avx512_core_bf16"). What a run's provenance line ends with, after
// "; ", and part of what decides its numbers (study/same_runs.h).
std::string GemmProvenance(const std::string& backend, const std::string& gemm, const std::string& precision);

class Gemm {
 public:
  // Throws std::invalid_argument for bf16 with openblas, and for bf16 on a
  // CPU without bf16 units (one line naming what the CPU has).
  // threads 0: ConfiguredThreads().
  Gemm(GemmKernel kernel, GemmPrecision precision, int threads = 0);
  ~Gemm();
  Gemm(const Gemm&) = delete;
  Gemm& operator=(const Gemm&) = delete;

  // C [M x N] (row stride ldc) = op(A) op(B); op(A) is M x K (A is K x M
  // when trans_a), op(B) is K x N (B is N x K when trans_b); lda, ldb are
  // the row strides of A and B as stored.
  void Multiply(bool trans_a, bool trans_b, int M, int N, int K, const float* A, int lda, const float* B, int ldb,
                float* C, int ldc);

  // bf16 only (no effect in fp32): a parameter array of n floats whose bf16
  // copy the products read when their B operand lies inside it, instead of
  // converting B at every call. Weights are B in the forward (X W^T) and
  // input-gradient (dZ W) products, so one copy per array serves both
  // (a dense B only: a strided block of an array is converted at the call).
  // WeightsChanged(base) says its fp32 values changed: the copy is remade,
  // one pass over the array, at the next product that reads it. The bits
  // are those of a conversion at each call (the same rounding), so the
  // numbers do not change. `base` must stay valid while the Gemm lives.
  void ShadowWeights(const float* base, size_t n);
  void WeightsChanged(const float* base);

  // Time spent in products (and bf16 conversions) goes to p's gemm (and
  // convert) when p is not null (sac_bench --profile).
  void set_profile(StepProfile* p) { profile_ = p; }

  GemmKernel kernel() const { return kernel_; }
  GemmPrecision precision() const { return precision_; }
  // The kernel in one word for provenance: "openblas", or the
  // implementation oneDNN picks on this CPU for a 256^3 product at this
  // precision ("brg:avx512_core", "brg:avx512_core_amx_bf16").
  std::string Isa() const;

 private:
  struct OneDnn;
  GemmKernel kernel_;
  GemmPrecision precision_;
  std::unique_ptr<OneDnn> dnnl_;
  std::string isa_;
  StepProfile* profile_ = nullptr;
};

}  // namespace obspace
