#include "obspace/rl/gemm.h"

#include <cblas.h>
#include <omp.h>
#if defined(__x86_64__)
#include <cpuid.h>
#endif

#include <dnnl.hpp>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "obspace/rl/runtime.h"

namespace obspace {

std::string GemmKernelName(GemmKernel k) { return k == GemmKernel::kOneDnn ? "onednn" : "openblas"; }
std::string GemmPrecisionName(GemmPrecision p) { return p == GemmPrecision::kBf16 ? "bf16" : "fp32"; }

GemmKernel ParseGemmKernel(const std::string& text) {
  if (text == "openblas") return GemmKernel::kOpenBlas;
  if (text == "onednn") return GemmKernel::kOneDnn;
  throw std::invalid_argument("sac.gemm='" + text + "' is not a GEMM kernel; valid: onednn, openblas");
}

GemmPrecision ParseGemmPrecision(const std::string& text) {
  if (text == "fp32") return GemmPrecision::kFp32;
  if (text == "bf16") return GemmPrecision::kBf16;
  throw std::invalid_argument("sac.precision='" + text + "' is not a precision; valid: fp32, bf16");
}

namespace {

struct CpuFeatures {
  bool avx2 = false, avx512f = false, avx512_bf16 = false, amx_bf16 = false;
};

CpuFeatures ReadCpu() {
  CpuFeatures f;
#if defined(__x86_64__)
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (__get_cpuid_count(7, 0, &a, &b, &c, &d)) {
    f.avx2 = (b >> 5) & 1;
    f.avx512f = (b >> 16) & 1;
    f.amx_bf16 = (d >> 22) & 1;
    const unsigned max_sub = a;
    if (max_sub >= 1 && __get_cpuid_count(7, 1, &a, &b, &c, &d)) f.avx512_bf16 = (a >> 5) & 1;
  }
#endif
  return f;
}

}  // namespace

// OBSPACE_HIDE_BF16=1 (tests): the CPU is taken to have no bf16 units, so
// the refusal is tested on machines that have them.
static bool HideBf16() {
  const char* v = std::getenv("OBSPACE_HIDE_BF16");
  return v != nullptr && std::string(v) == "1";
}

std::string CpuBf16Units() {
  if (HideBf16()) return "";
  const CpuFeatures f = ReadCpu();
  return f.amx_bf16 ? "amx_bf16" : f.avx512_bf16 ? "avx512_bf16" : "";
}

std::string CpuMatrixUnits() {
  const CpuFeatures f = ReadCpu();
  if (!HideBf16() && f.amx_bf16) return "AMX-BF16";
  if (!HideBf16() && f.avx512_bf16) return "AVX512-BF16";
  if (f.avx512f) return "AVX-512 without AVX512-BF16 or AMX";
  if (f.avx2) return "AVX2, no AVX-512, AVX512-BF16 or AMX";
  return "neither AVX2 nor AVX-512";
}

void RequireBf16Units() {
  if (!CpuBf16Units().empty()) return;
  throw std::invalid_argument("sac.precision=bf16 needs a CPU with AMX-BF16 or AVX512-BF16; this one has " +
                              CpuMatrixUnits() + " (use sac.precision=fp32)");
}

// The oneDNN side: one matmul primitive (and, for bf16, one reorder per
// operand into a dense bf16 copy) per shape, strides and transposes, made on
// first use and reused; memory objects are rebound to the caller's pointers.
struct Gemm::OneDnn {
  using Key = std::tuple<bool, bool, int, int, int, int, int, int, bool>;  // ..., B read from a weight shadow
  struct Entry {
    dnnl::matmul mm;
    dnnl::memory a, b, c;                 // the caller's fp32 operands (handles set per call)
    dnnl::memory a16, b16;                // bf16 copies (bf16 only)
    dnnl::reorder to_a16, to_b16;
  };
  // A parameter array's bf16 copy (ShadowWeights), remade when stale.
  struct Shadow {
    const float* base;
    size_t n;
    dnnl::memory f32, bf16;
    dnnl::reorder convert;
    bool stale = true;
  };
  dnnl::engine eng{dnnl::engine::kind::cpu, 0};
  dnnl::stream strm{eng};
  std::map<Key, Entry> entries;
  std::set<std::string> impls;
  std::vector<Shadow> shadows;

  // The shadow holding p, or null.
  Shadow* ShadowOf(const float* p) {
    for (Shadow& s : shadows)
      if (p >= s.base && p < s.base + s.n) return &s;
    return nullptr;
  }

  // bf16 with b_shadow: B (dense) is read in bf16 from a shadow (no
  // conversion at the call).
  Entry& Get(bool bf16, bool ta, bool tb, int M, int N, int K, int lda, int ldb, int ldc, bool b_shadow = false) {
    const Key key{ta, tb, M, N, K, lda, ldb, ldc, b_shadow};
    auto it = entries.find(key);
    if (it != entries.end()) return it->second;
    using dt = dnnl::memory::data_type;
    using dims = dnnl::memory::dims;
    // op(A) is M x K: A stored K x M (row stride lda) when transposed.
    const dims a_str = ta ? dims{1, lda} : dims{lda, 1};
    const dims b_str = tb ? dims{1, ldb} : dims{ldb, 1};
    const dnnl::memory::desc a_md({M, K}, dt::f32, a_str), b_md({K, N}, dt::f32, b_str), c_md({M, N}, dt::f32, dims{ldc, 1});
    Entry e;
    e.a = dnnl::memory(a_md, eng, DNNL_MEMORY_NONE);
    e.b = dnnl::memory(b_md, eng, DNNL_MEMORY_NONE);
    e.c = dnnl::memory(c_md, eng, DNNL_MEMORY_NONE);
    dnnl::matmul::primitive_desc pd;
    // Strict: an fp32 product stays fp32 whatever ONEDNN_DEFAULT_FPMATH_MODE says.
    dnnl::primitive_attr attr;
    attr.set_fpmath_mode(dnnl::fpmath_mode::strict);
    if (bf16) {
      // Dense bf16 copies in the operands' own orientation (reorders read the strides).
      const dims a16_str = ta ? dims{1, M} : dims{K, 1};
      const dims b16_str = tb ? dims{1, K} : dims{N, 1};
      const dnnl::memory::desc a16_md({M, K}, dt::bf16, a16_str), b16_md({K, N}, dt::bf16, b16_str);
      e.a16 = dnnl::memory(a16_md, eng);
      e.to_a16 = dnnl::reorder(e.a, e.a16);
      // A shadowed B is dense (Multiply), so it has b16_md's layout: only
      // its memory is the shadow's (bound per call) instead of a copy.
      e.b16 = b_shadow ? dnnl::memory(b16_md, eng, DNNL_MEMORY_NONE) : dnnl::memory(b16_md, eng);
      if (!b_shadow) e.to_b16 = dnnl::reorder(e.b, e.b16);
      pd = dnnl::matmul::primitive_desc(dnnl::matmul::desc(a16_md, b16_md, c_md), attr, eng);
    } else {
      pd = dnnl::matmul::primitive_desc(dnnl::matmul::desc(a_md, b_md, c_md), attr, eng);
    }
    impls.insert(pd.impl_info_str());
    e.mm = dnnl::matmul(pd);
    return entries.emplace(key, std::move(e)).first->second;
  }
};

Gemm::Gemm(GemmKernel kernel, GemmPrecision precision, int threads) : kernel_(kernel), precision_(precision) {
  if (precision == GemmPrecision::kBf16 && kernel != GemmKernel::kOneDnn) {
    throw std::invalid_argument("sac.precision=bf16 needs sac.gemm=onednn (OpenBLAS has no bf16 GEMM here)");
  }
  if (precision == GemmPrecision::kBf16) RequireBf16Units();
  if (kernel == GemmKernel::kOneDnn) {
    // oneDNN runs on OpenMP here: one thread per trial (no oversubscription in the pool).
    omp_set_num_threads(threads > 0 ? threads : ConfiguredThreads());
    dnnl_ = std::make_unique<OneDnn>();
    // What oneDNN picks on this CPU, known before the first product: the
    // implementation of a [256 x 256] x [256 x 256] forward product.
    dnnl_->Get(precision == GemmPrecision::kBf16, false, true, 256, 256, 256, 256, 256, 256);
    isa_ = *dnnl_->impls.begin();
    // cpuid may say yes while oneDNN cannot use the units (ONEDNN_MAX_CPU_ISA,
    // an OS without AVX-512 state): then it emulates, which bf16 never does here.
    if (precision == GemmPrecision::kBf16 && isa_.find("bf16") == std::string::npos && isa_.find("amx") == std::string::npos) {
      throw std::invalid_argument("sac.precision=bf16: oneDNN would run bf16 as '" + isa_ +
                                  "', not on bf16 units (ONEDNN_MAX_CPU_ISA set, or AVX-512 state off?); use sac.precision=fp32");
    }
    const dnnl_version_t* v = dnnl_version();
    isa_ += " (oneDNN " + std::to_string(v->major) + "." + std::to_string(v->minor) + "." + std::to_string(v->patch) + ")";
  }
}

Gemm::~Gemm() = default;

// A matmul on its three arguments through the C API: the C++ execute
// builds a hash map of arguments at every call, a microsecond that shows at
// the small products (IDP's 256 x 64 x 64 take about 20).
static void Execute(const dnnl::matmul& mm, const dnnl::stream& strm, const dnnl::memory& src,
                    const dnnl::memory& weights, const dnnl::memory& dst) {
  const dnnl_exec_arg_t args[3] = {{DNNL_ARG_SRC, src.get()}, {DNNL_ARG_WEIGHTS, weights.get()}, {DNNL_ARG_DST, dst.get()}};
  dnnl::error::wrap_c_api(dnnl_primitive_execute(mm.get(), strm.get(), 3, args), "could not execute a matmul");
}

void Gemm::Multiply(bool trans_a, bool trans_b, int M, int N, int K, const float* A, int lda, const float* B, int ldb,
                    float* C, int ldc) {
  ProfileClock clock(profile_);
  if (kernel_ == GemmKernel::kOpenBlas) {
    cblas_sgemm(CblasRowMajor, trans_a ? CblasTrans : CblasNoTrans, trans_b ? CblasTrans : CblasNoTrans, M, N, K, 1.0f,
                A, lda, B, ldb, 0.0f, C, ldc);
    clock.Lap(&StepProfile::gemm);
    return;
  }
  const bool bf16 = precision_ == GemmPrecision::kBf16;
  // Only a dense B (its rows back to back) is read from a shadow: then the
  // product sees the layout of the per-call copy it replaces, so oneDNN picks
  // the same kernel. A strided block of a parameter array (the critic's
  // action columns) is converted at the call as before.
  const bool dense_b = ldb == (trans_b ? K : N);
  OneDnn::Shadow* shadow = bf16 && dense_b ? dnnl_->ShadowOf(B) : nullptr;
  OneDnn::Entry& e = dnnl_->Get(bf16, trans_a, trans_b, M, N, K, lda, ldb, ldc, shadow != nullptr);
  e.a.set_data_handle(const_cast<float*>(A));
  e.b.set_data_handle(const_cast<float*>(B));
  e.c.set_data_handle(C);
  if (bf16) {
    e.to_a16.execute(dnnl_->strm, e.a, e.a16);
    if (shadow) {
      if (shadow->stale) {
        shadow->convert.execute(dnnl_->strm, shadow->f32, shadow->bf16);
        shadow->stale = false;
      }
      e.b16.set_data_handle(static_cast<uint16_t*>(shadow->bf16.get_data_handle()) + (B - shadow->base));
    } else {
      e.to_b16.execute(dnnl_->strm, e.b, e.b16);
    }
    if (profile_) dnnl_->strm.wait();
    clock.Lap(&StepProfile::convert);
    Execute(e.mm, dnnl_->strm, e.a16, e.b16, e.c);
  } else {
    Execute(e.mm, dnnl_->strm, e.a, e.b, e.c);
  }
  dnnl_->strm.wait();
  clock.Lap(&StepProfile::gemm);
}

void Gemm::ShadowWeights(const float* base, size_t n) {
  if (precision_ != GemmPrecision::kBf16 || n == 0) return;
  using dt = dnnl::memory::data_type;
  const dnnl::memory::dims dims{static_cast<dnnl::memory::dim>(n)};
  OneDnn::Shadow s{base, n};
  s.f32 = dnnl::memory({dims, dt::f32, dnnl::memory::format_tag::a}, dnnl_->eng, const_cast<float*>(base));
  s.bf16 = dnnl::memory({dims, dt::bf16, dnnl::memory::format_tag::a}, dnnl_->eng);
  s.convert = dnnl::reorder(s.f32, s.bf16);
  dnnl_->shadows.push_back(std::move(s));
}

void Gemm::WeightsChanged(const float* base) {
  if (precision_ != GemmPrecision::kBf16) return;
  if (OneDnn::Shadow* s = dnnl_->ShadowOf(base)) s->stale = true;
}

std::string GemmProvenance(const std::string& backend, const std::string& gemm, const std::string& precision) {
  if (backend != "fused" || gemm == "openblas") return "";
  // One probe per precision and process (a primitive's creation).
  static std::mutex mu;
  static std::map<std::string, std::string> isa;
  std::lock_guard lock(mu);
  auto it = isa.find(precision);
  if (it == isa.end()) it = isa.emplace(precision, Gemm(ParseGemmKernel(gemm), ParseGemmPrecision(precision)).Isa()).first;
  return "GEMM " + gemm + " " + precision + " " + it->second;
}

std::string Gemm::Isa() const { return kernel_ == GemmKernel::kOpenBlas ? "openblas" : isa_; }

}  // namespace obspace
