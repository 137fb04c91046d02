#include "obspace/rl/fused_sac.h"

#include <cblas.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "obspace/rl/sac_init.h"

namespace obspace {
namespace {

constexpr float kLog2 = 0.69314718055994530942f;
constexpr float kHalfLog2Pi = 0.91893853320467274178f;
constexpr size_t kAlign = 16;  // floats (64 bytes)

size_t RoundUp(size_t n) { return (n + kAlign - 1) / kAlign * kAlign; }

// Reserves n floats at an aligned offset of a layout under construction.
size_t Take(size_t& cursor, size_t n) {
  const size_t off = cursor;
  cursor = RoundUp(cursor + n);
  return off;
}

// Z [B x N] (ldz) = X [B x K] (ldx) * W^T, W [N x K] row-major.
inline void GemmXWt(Gemm& g, int B, int N, int K, const float* X, int ldx, const float* W, float* Z, int ldz) {
  g.Multiply(false, true, B, N, K, X, ldx, W, K, Z, ldz);
}

// dX [B x K] (ldx) = dZ [B x N] (ldz) * W, W [N x K].
inline void GemmDzW(Gemm& g, int B, int N, int K, const float* dZ, int ldz, const float* W, float* dX, int ldx) {
  g.Multiply(false, false, B, K, N, dZ, ldz, W, K, dX, ldx);
}

// dW [N x K] = dZ^T [N x B] * X [B x K].
inline void GemmDzTX(Gemm& g, int B, int N, int K, const float* dZ, int ldz, const float* X, int ldx, float* dW) {
  g.Multiply(true, false, N, K, B, dZ, ldz, X, ldx, dW, K);
}

// The elementwise kernels below are compiled for AVX-512, AVX2 and baseline
// x86-64, picked once at load time (GCC function multiversioning).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define OBSPACE_SIMD __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define OBSPACE_SIMD
#endif

// Z = relu(Z + b) on B contiguous rows of n.
OBSPACE_SIMD void BiasRelu(float* __restrict z, const float* __restrict b, int B, int n) {
  for (int r = 0; r < B; ++r) {
    float* __restrict row = z + static_cast<size_t>(r) * n;
    for (int j = 0; j < n; ++j) {
      const float v = row[j] + b[j];
      row[j] = v > 0.0f ? v : 0.0f;
    }
  }
}

// ReLU backward in place (dZ = dH where H > 0, as LibTorch's threshold_backward
// on the result) and the bias gradient: db += column sums of dZ.
OBSPACE_SIMD void ReluBackBias(float* __restrict dh, const float* __restrict h, float* __restrict db, int B, int n) {
  for (int r = 0; r < B; ++r) {
    float* __restrict d = dh + static_cast<size_t>(r) * n;
    const float* __restrict x = h + static_cast<size_t>(r) * n;
    for (int j = 0; j < n; ++j) {
      const float v = x[j] > 0.0f ? d[j] : 0.0f;
      d[j] = v;
      db[j] += v;
    }
  }
}

OBSPACE_SIMD void ReluBack(float* __restrict dh, const float* __restrict h, size_t n) {
  for (size_t j = 0; j < n; ++j) dh[j] = h[j] > 0.0f ? dh[j] : 0.0f;
}

// Output layer q_k = h_k . w_k + b_k of the twins (h: B x 2H, twin k in
// columns kH..kH+H-1), backward: weight gradients gw_k += dq_k h_k, and the
// last hidden layer's ReLU backward d = (h > 0) dq_k w_k with its bias
// gradient gb += d, in one pass over the activations.
OBSPACE_SIMD void TwinOutBackward(const float* __restrict h, float* __restrict d, const float* __restrict dq1,
                                  const float* __restrict dq2, const float* __restrict w1,
                                  const float* __restrict w2, float* __restrict gw1, float* __restrict gw2,
                                  float* __restrict gb, int B, int H) {
  for (int r = 0; r < B; ++r) {
    const float* __restrict hr = h + static_cast<size_t>(r) * 2 * H;
    float* __restrict dr = d + static_cast<size_t>(r) * 2 * H;
    const float g1 = dq1[r], g2 = dq2[r];
    for (int j = 0; j < H; ++j) {
      const float x = hr[j];
      gw1[j] += g1 * x;
      const float v = x > 0.0f ? g1 * w1[j] : 0.0f;
      dr[j] = v;
      gb[j] += v;
    }
    for (int j = 0; j < H; ++j) {
      const float x = hr[H + j];
      gw2[j] += g2 * x;
      const float v = x > 0.0f ? g2 * w2[j] : 0.0f;
      dr[H + j] = v;
      gb[H + j] += v;
    }
  }
}

// The same without weight gradients (critics frozen in the actor step).
OBSPACE_SIMD void TwinOutBackwardToInput(const float* __restrict h, float* __restrict d, const float* __restrict dq1,
                                         const float* __restrict dq2, const float* __restrict w1,
                                         const float* __restrict w2, int B, int H) {
  for (int r = 0; r < B; ++r) {
    const float* __restrict hr = h + static_cast<size_t>(r) * 2 * H;
    float* __restrict dr = d + static_cast<size_t>(r) * 2 * H;
    const float g1 = dq1[r], g2 = dq2[r];
    for (int j = 0; j < H; ++j) dr[j] = hr[j] > 0.0f ? g1 * w1[j] : 0.0f;
    for (int j = 0; j < H; ++j) dr[H + j] = hr[H + j] > 0.0f ? g2 * w2[j] : 0.0f;
  }
}

// LibTorch 1.13 Adam's scalar coefficients for step `step`, in float as its
// kernels apply them (betas 0.9 / 0.999, eps 1e-8, no weight decay).
struct AdamCoeffs {
  float b1, c1, b2, c2, sqrt_bc2, eps, neg_step;
};

AdamCoeffs MakeAdamCoeffs(int64_t step, double lr) {
  const double bc1 = 1.0 - std::pow(0.9, static_cast<double>(step));
  const double bc2 = 1.0 - std::pow(0.999, static_cast<double>(step));
  return {0.9f, static_cast<float>(1.0 - 0.9), 0.999f, static_cast<float>(1.0 - 0.999),
          static_cast<float>(std::sqrt(bc2)), 1e-8f, static_cast<float>(-(lr / bc1))};
}

// One Adam step over a contiguous array: m = b1 m + (1-b1) g; v = b2 v +
// (1-b2) g^2; p += -lr/bc1 * m / (sqrt(v)/sqrt(bc2) + eps).
OBSPACE_SIMD void AdamLoop(float* __restrict p, const float* __restrict g, float* __restrict m, float* __restrict v,
                           size_t n, AdamCoeffs k) {
  for (size_t i = 0; i < n; ++i) {
    const float gi = g[i];
    const float mi = m[i] * k.b1 + k.c1 * gi;
    const float vi = v[i] * k.b2 + k.c2 * gi * gi;
    m[i] = mi;
    v[i] = vi;
    const float denom = std::sqrt(vi) / k.sqrt_bc2 + k.eps;
    p[i] = p[i] + k.neg_step * (mi / denom);
  }
}

// The same, followed by the Polyak step of the target on the updated value:
// t = t (1 - tau) + tau p (the critics do not change between their Adam step
// and the Polyak step, so one pass does both).
OBSPACE_SIMD void AdamPolyakLoop(float* __restrict p, const float* __restrict g, float* __restrict m,
                                 float* __restrict v, float* __restrict t, size_t n, AdamCoeffs k, float keep,
                                 float mix) {
  for (size_t i = 0; i < n; ++i) {
    const float gi = g[i];
    const float mi = m[i] * k.b1 + k.c1 * gi;
    const float vi = v[i] * k.b2 + k.c2 * gi * gi;
    m[i] = mi;
    v[i] = vi;
    const float denom = std::sqrt(vi) / k.sqrt_bc2 + k.eps;
    const float pi = p[i] + k.neg_step * (mi / denom);
    p[i] = pi;
    t[i] = t[i] * keep + mix * pi;
  }
}

// Elementwise math over arrays padded to whole vectors: glibc's libmvec AVX2
// variants (8 floats or 4 doubles per call; at most a few ulp from the
// scalar functions) where the CPU has AVX2 and FMA, the scalar functions
// otherwise. Each call fills n rounded up to a whole vector (both arrays
// must hold that many). Float ops: kExp, kTanh, kLog1p; double: kLog, kCos, kSin.
enum class MathOp { kExp, kTanh, kLog1p, kLog, kCos, kSin };

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__GLIBC__)
#define OBSPACE_MVEC 1
extern "C" {
__attribute__((target("avx2,fma"))) __m256 _ZGVdN8v_expf(__m256);
__attribute__((target("avx2,fma"))) __m256 _ZGVdN8v_tanhf(__m256);
__attribute__((target("avx2,fma"))) __m256 _ZGVdN8v_log1pf(__m256);
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_log(__m256d);
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_cos(__m256d);
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_sin(__m256d);
}
__attribute__((target("avx2,fma"))) void ApplyAvx2(MathOp op, const float* x, float* y, size_t n) {
  for (size_t i = 0; i < n; i += 8) {
    const __m256 v = _mm256_load_ps(x + i);
    _mm256_store_ps(y + i, op == MathOp::kExp    ? _ZGVdN8v_expf(v)
                           : op == MathOp::kTanh ? _ZGVdN8v_tanhf(v)
                                                 : _ZGVdN8v_log1pf(v));
  }
}
__attribute__((target("avx2,fma"))) void ApplyAvx2(MathOp op, const double* x, double* y, size_t n) {
  for (size_t i = 0; i < n; i += 4) {
    const __m256d v = _mm256_loadu_pd(x + i);
    _mm256_storeu_pd(y + i, op == MathOp::kLog   ? _ZGVdN4v_log(v)
                           : op == MathOp::kCos ? _ZGVdN4v_cos(v)
                                                : _ZGVdN4v_sin(v));
  }
}
#endif

template <class T>
T Scalar(MathOp op, T x) {
  switch (op) {
    case MathOp::kExp: return std::exp(x);
    case MathOp::kTanh: return std::tanh(x);
    case MathOp::kLog1p: return std::log1p(x);
    case MathOp::kLog: return std::log(x);
    case MathOp::kCos: return std::cos(x);
    case MathOp::kSin: return std::sin(x);
  }
  return x;
}

template <class T>
void Apply(MathOp op, const T* x, T* y, size_t n) {
  constexpr size_t kLanes = 32 / sizeof(T);
  n = (n + kLanes - 1) / kLanes * kLanes;
#ifdef OBSPACE_MVEC
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2) return ApplyAvx2(op, x, y, n);
#endif
  for (size_t i = 0; i < n; ++i) y[i] = Scalar(op, x[i]);
}

// Standard normals by Box-Muller, both values of each pair used: the uniform
// pairs are drawn in order, then log, cos and sin run as vector calls over
// the scratch arrays `bm` (4 x RoundUp4(pairs) doubles).
void FillNormal(Rng& rng, float* out, size_t n, double* bm) {
  const size_t pairs = (n + 1) / 2, stride = (pairs + 3) / 4 * 4;
  double *u1 = bm, *u2 = bm + stride, *c = bm + 2 * stride, *sn = bm + 3 * stride;
  for (size_t p = 0; p < pairs; ++p) {
    double a = rng.Uniform01();
    while (a <= 0.0) a = rng.Uniform01();
    u1[p] = a;
    u2[p] = 2.0 * M_PI * rng.Uniform01();
  }
  for (size_t p = pairs; p < stride; ++p) u1[p] = 1.0, u2[p] = 0.0;  // padding
  Apply(MathOp::kLog, u1, u1, pairs);
  Apply(MathOp::kCos, u2, c, pairs);
  Apply(MathOp::kSin, u2, sn, pairs);
  for (size_t p = 0; p < pairs; ++p) {
    const double r = std::sqrt(-2.0 * u1[p]);
    out[2 * p] = static_cast<float>(r * c[p]);
    if (2 * p + 1 < n) out[2 * p + 1] = static_cast<float>(r * sn[p]);
  }
}

// Keep mask: 1 with probability `keep`, 32 random bits per draw.
void FillKeep(Rng& rng, float* out, size_t n, double keep) {
  const uint64_t threshold = static_cast<uint64_t>(keep * 4294967296.0);
  for (size_t i = 0; i < n; i += 2) {
    const uint64_t x = rng.Next();
    out[i] = (x & 0xFFFFFFFFULL) < threshold ? 1.0f : 0.0f;
    if (i + 1 < n) out[i + 1] = (x >> 32) < threshold ? 1.0f : 0.0f;
  }
}

}  // namespace

AlignedFloats::AlignedFloats(size_t n) : n_(n) {
  const size_t bytes = std::max<size_t>(64, RoundUp(n) * sizeof(float));
  p_.reset(static_cast<float*>(std::aligned_alloc(64, bytes)));
  if (!p_) throw std::bad_alloc();
  std::memset(p_.get(), 0, bytes);
}

FusedSac::FusedSac(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim)
    : cfg_(cfg),
      gemm_(ParseGemmKernel(cfg.gemm), ParseGemmPrecision(cfg.precision)),
      obs_dim_(obs_dim),
      act_dim_(act_dim),
      critic_obs_dim_(critic_obs_dim > 0 ? critic_obs_dim : obs_dim),
      hidden_(cfg.hidden),
      L_(static_cast<int>(cfg.hidden.size())),
      target_entropy_(cfg.target_entropy != 0.0 ? cfg.target_entropy : -static_cast<double>(act_dim)),
      rng_(seed ^ 0xF05EDF05EDULL),
      seed_(seed) {
  if (obs_dim < 1 || act_dim < 1 || hidden_.empty())
    throw std::invalid_argument("FusedSac needs obs_dim, act_dim >= 1 and at least one hidden layer");
  BuildLayout();
  actor_ = AlignedFloats(actor_size_);
  actor_g_ = AlignedFloats(actor_size_);
  actor_opt_.m = AlignedFloats(actor_size_);
  actor_opt_.v = AlignedFloats(actor_size_);
  critic_ = AlignedFloats(critic_size_);
  target_ = AlignedFloats(critic_size_);
  critic_g_ = AlignedFloats(critic_size_);
  critic_opt_.m = AlignedFloats(critic_size_);
  critic_opt_.v = AlignedFloats(critic_size_);
  const int widest = std::max(obs_dim_, *std::max_element(hidden_.begin(), hidden_.end()));
  act_h0_ = AlignedFloats(widest);
  act_h1_ = AlignedFloats(widest);
  act_heads_ = AlignedFloats(2 * act_dim_);
  Reserve(cfg.batch_size);
  // bf16: the products read bf16 copies of the parameters, remade once after
  // each change (UpdateCore), not converted at every product.
  gemm_.ShadowWeights(actor_.data(), actor_size_);
  gemm_.ShadowWeights(critic_.data(), critic_size_);
  gemm_.ShadowWeights(target_.data(), critic_size_);
  // The same initial weights as TorchSac for this seed (LibTorch's default
  // initialization, reproduced without LibTorch: rl/sac_init.h).
  ImportState(InitialSacState(cfg, obs_dim, act_dim, seed, critic_obs_dim_));
}

void FusedSac::ShrinkInputGroups(const std::vector<std::vector<int>>& groups, const std::vector<double>& tau,
                                 bool critics) {
  // W is row-major with `rows` rows of stride ld; the group's columns shrink as one block.
  const auto shrink = [](float* W, int rows, int ld, const std::vector<int>& cols, double t) {
    double sq = 0.0;
    for (int r = 0; r < rows; ++r)
      for (int c : cols) sq += static_cast<double>(W[static_cast<size_t>(r) * ld + c]) * W[static_cast<size_t>(r) * ld + c];
    const double norm = std::sqrt(sq);
    const float f = norm > t ? static_cast<float>(1.0 - t / norm) : 0.0f;
    for (int r = 0; r < rows; ++r)
      for (int c : cols) W[static_cast<size_t>(r) * ld + c] *= f;
  };
  const int H0 = hidden_[0];
  for (size_t g = 0; g < groups.size(); ++g) shrink(actor_.data() + aw_[0], H0, obs_dim_, groups[g], tau.at(g));
  gemm_.WeightsChanged(actor_.data());
  if (!critics) return;
  // Both twins' first layers are one [2 H0 x (C + A)] block; the group's
  // columns of both shrink as one.
  for (size_t g = 0; g < groups.size(); ++g)
    shrink(critic_.data() + cw_[0][0], 2 * H0, critic_obs_dim_ + act_dim_, groups[g], tau.at(g));
  gemm_.WeightsChanged(critic_.data());
}

void FusedSac::BuildLayout() {
  const size_t O = obs_dim_, A = act_dim_, OA = critic_obs_dim_ + A;  // OA: the critic's input width
  // Actor: trunk layers, then the two heads stacked.
  size_t cur = 0, tor = 0;
  aw_.assign(L_, 0);
  ab_.assign(L_, 0);
  actor_segs_.clear();
  actor_acc_.clear();
  size_t in = O;
  for (int l = 0; l < L_; ++l) {
    const size_t h = hidden_[l];
    aw_[l] = Take(cur, h * in);
    ab_[l] = Take(cur, h);
    actor_segs_.push_back({tor, aw_[l], h * in});
    tor += h * in;
    actor_segs_.push_back({tor, ab_[l], h});
    tor += h;
    actor_acc_.push_back({ab_[l], h});
    in = h;
  }
  const size_t H = in;
  ahw_ = Take(cur, 2 * A * H);
  ahb_ = Take(cur, 2 * A);
  actor_acc_.push_back({ahb_, 2 * A});
  for (size_t head = 0; head < 2; ++head) {  // mu, then log_std
    actor_segs_.push_back({tor, ahw_ + head * A * H, A * H});
    tor += A * H;
    actor_segs_.push_back({tor, ahb_ + head * A, A});
    tor += A;
  }
  actor_size_ = cur;
  actor_torch_size_ = tor;

  // Critic: twin first layer as one block, later layers per twin, twin biases side by side.
  cur = 0;
  cw_.assign(L_ + 1, {0, 0});
  cb_.assign(L_, 0);
  critic_acc_.clear();
  const size_t H0 = hidden_[0];
  cw_[0][0] = Take(cur, 2 * H0 * OA);
  cw_[0][1] = cw_[0][0] + H0 * OA;
  cb_[0] = Take(cur, 2 * H0);
  critic_acc_.push_back({cb_[0], 2 * H0});
  for (int l = 1; l < L_; ++l) {
    const size_t h = hidden_[l], p = hidden_[l - 1];
    cw_[l][0] = Take(cur, h * p);
    cw_[l][1] = Take(cur, h * p);
    cb_[l] = Take(cur, 2 * h);
    critic_acc_.push_back({cb_[l], 2 * h});
  }
  cwo_[0] = Take(cur, H);
  cwo_[1] = Take(cur, H);
  cbo_ = Take(cur, 2);
  critic_acc_.push_back({cwo_[0], H});
  critic_acc_.push_back({cwo_[1], H});
  critic_acc_.push_back({cbo_, 2});
  critic_size_ = cur;
  // LibTorch order: q1's layers (weight, bias each), then q2's.
  tor = 0;
  critic_segs_.clear();
  for (size_t k = 0; k < 2; ++k) {
    critic_segs_.push_back({tor, cw_[0][k], H0 * OA});
    tor += H0 * OA;
    critic_segs_.push_back({tor, cb_[0] + k * H0, H0});
    tor += H0;
    for (int l = 1; l < L_; ++l) {
      const size_t h = hidden_[l], p = hidden_[l - 1];
      critic_segs_.push_back({tor, cw_[l][k], h * p});
      tor += h * p;
      critic_segs_.push_back({tor, cb_[l] + k * h, h});
      tor += h;
    }
    critic_segs_.push_back({tor, cwo_[k], H});
    tor += H;
    critic_segs_.push_back({tor, cbo_ + k, 1});
    tor += 1;
  }
  critic_torch_size_ = tor;
}

void FusedSac::Reserve(int rows) {
  if (rows <= rows_) return;
  rows_ = rows;
  const size_t B = rows, O = obs_dim_, A = act_dim_;
  xa_ = AlignedFloats(B * O);
  ha_.clear();
  dha_.clear();
  hc_.clear();
  dhc_.clear();
  for (int h : hidden_) {
    ha_.emplace_back(B * h);
    dha_.emplace_back(B * h);
    hc_.emplace_back(2 * B * h);
    dhc_.emplace_back(2 * B * h);
  }
  heads_ = AlignedFloats(B * 2 * A);
  dheads_ = AlignedFloats(B * 2 * A);
  std_eps_ = AlignedFloats(B * A);
  in_range_ = AlignedFloats(B * A);
  s_ls_ = AlignedFloats(B * A);
  s_u_ = AlignedFloats(B * A);
  s_t_ = AlignedFloats(B * A);
  s_sp_ = AlignedFloats(B * A);
  bm_.assign(4 * (((B * A + 1) / 2 + 3) / 4 * 4), 0.0);  // FillNormal's 4 arrays
  logp_ = AlignedFloats(B);
  xc_ = AlignedFloats(B * (critic_obs_dim_ + A));
  q1_ = AlignedFloats(B);
  q2_ = AlignedFloats(B);
  dq1_ = AlignedFloats(B);
  dq2_ = AlignedFloats(B);
  y_ = AlignedFloats(B);
  da_ = AlignedFloats(B * A);
  mask_next_ = AlignedFloats(B * O);
  mask_cur_ = AlignedFloats(B * O);
  eps_next_ = AlignedFloats(B * A);
  eps_cur_ = AlignedFloats(B * A);
}

void FusedSac::Act(std::span<const float> obs, bool deterministic, Rng& rng, std::span<float> action) {
  // One observation through the actor with sgemv (bias copied into the
  // output, then y += W x), the heads in one product.
  const float* x = obs.data();
  float* out = act_h0_.data();
  int in = obs_dim_;
  const float* P = actor_.data();
  for (int l = 0; l < L_; ++l) {
    const int h = hidden_[l];
    std::memcpy(out, P + ab_[l], sizeof(float) * h);
    cblas_sgemv(CblasRowMajor, CblasNoTrans, h, in, 1.0f, P + aw_[l], in, x, 1, 1.0f, out, 1);
    for (int i = 0; i < h; ++i) out[i] = out[i] > 0.0f ? out[i] : 0.0f;
    x = out;
    out = (out == act_h0_.data()) ? act_h1_.data() : act_h0_.data();
    in = h;
  }
  float* heads = act_heads_.data();
  std::memcpy(heads, P + ahb_, sizeof(float) * 2 * act_dim_);
  cblas_sgemv(CblasRowMajor, CblasNoTrans, 2 * act_dim_, in, 1.0f, P + ahw_, in, x, 1, 1.0f, heads, 1);
  for (int i = 0; i < act_dim_; ++i) {
    double u = heads[i];
    if (!deterministic) {
      const double ls = std::clamp<double>(heads[act_dim_ + i], cfg_.log_std_min, cfg_.log_std_max);
      u += std::exp(ls) * rng.Normal();
    }
    action[i] = static_cast<float>(std::tanh(u));
  }
}

void FusedSac::ActorForward(const float* obs, const float* mask, int B) {
  const int O = obs_dim_;
  const float* x = obs;
  if (cfg_.dropout > 0.0) {
    // Inverted dropout on the input: x * keep / (1 - p).
    const float keep = static_cast<float>(1.0 - cfg_.dropout);
    float* __restrict xa = xa_.data();
    const size_t n = static_cast<size_t>(B) * O;
    for (size_t i = 0; i < n; ++i) xa[i] = obs[i] * mask[i] / keep;
    x = xa;
  }
  x_in_ = x;
  const float* P = actor_.data();
  int in = O;
  for (int l = 0; l < L_; ++l) {
    const int h = hidden_[l];
    GemmXWt(gemm_, B, h, in, x, in, P + aw_[l], ha_[l].data(), h);
    BiasRelu(ha_[l].data(), P + ab_[l], B, h);
    x = ha_[l].data();
    in = h;
  }
  const int A2 = 2 * act_dim_;
  float* heads = heads_.data();
  GemmXWt(gemm_, B, A2, in, x, in, P + ahw_, heads, A2);
  const float* b = P + ahb_;
  for (int r = 0; r < B; ++r)
    for (int j = 0; j < A2; ++j) heads[r * A2 + j] += b[j];
}

void FusedSac::Sample(const float* eps, int B, float* a, int lda, bool for_grad) {
  const int A = act_dim_;
  const size_t n = static_cast<size_t>(B) * A;
  const float lo = static_cast<float>(cfg_.log_std_min), hi = static_cast<float>(cfg_.log_std_max);
  const float* heads = heads_.data();
  float* __restrict ls = s_ls_.data();
  float* __restrict u = s_u_.data();
  float* __restrict t = s_t_.data();
  float* __restrict sp = s_sp_.data();
  // Vector passes over the B x A elements (the transcendental functions as
  // 8-wide calls), then one pass per row for the log prob.
  for (int r = 0; r < B; ++r)
    for (int i = 0; i < A; ++i) ls[r * A + i] = std::min(std::max(heads[r * 2 * A + A + i], lo), hi);
  Apply(MathOp::kExp, ls, t, n);  // std
  for (int r = 0; r < B; ++r) {
    for (int i = 0; i < A; ++i) {
      const size_t k = static_cast<size_t>(r) * A + i;
      const float se = t[k] * eps[k];
      u[k] = heads[r * 2 * A + i] + se;  // reparameterization
      if (for_grad) std_eps_.data()[k] = se;
    }
  }
  for (size_t k = 0; k < n; ++k) sp[k] = -2.0f * u[k];
  Apply(MathOp::kExp, sp, t, n);
  Apply(MathOp::kLog1p, t, t, n);  // softplus(-2u) = log1p(exp(-2u)), linear above 20 (LibTorch's threshold)
  for (size_t k = 0; k < n; ++k) sp[k] = sp[k] > 20.0f ? sp[k] : t[k];
  Apply(MathOp::kTanh, u, t, n);  // the squashed action
  for (int r = 0; r < B; ++r) {
    float gauss = 0.0f, squash = 0.0f;
    for (int i = 0; i < A; ++i) {
      const size_t k = static_cast<size_t>(r) * A + i;
      const float e = eps[k];
      a[r * lda + i] = t[k];
      // log N(u; mu, std) and the tanh correction 2 (log 2 - u - softplus(-2u)).
      gauss += -0.5f * (e * e) - ls[k] - kHalfLog2Pi;
      squash += 2.0f * (kLog2 - u[k] - sp[k]);
      if (for_grad) {
        const float raw = heads[r * 2 * A + A + i];
        in_range_.data()[k] = (raw >= lo && raw <= hi) ? 1.0f : 0.0f;
      }
    }
    logp_.data()[r] = gauss - squash;
  }
}

void FusedSac::CriticForward(const float* P, int B) {
  const int OA = critic_obs_dim_ + act_dim_;
  const int H0 = hidden_[0];
  // Both twins' first layers in one GEMM: B x 2H0.
  GemmXWt(gemm_, B, 2 * H0, OA, xc_.data(), OA, P + cw_[0][0], hc_[0].data(), 2 * H0);
  BiasRelu(hc_[0].data(), P + cb_[0], B, 2 * H0);
  for (int l = 1; l < L_; ++l) {
    const int h = hidden_[l], p = hidden_[l - 1];
    for (int k = 0; k < 2; ++k)
      GemmXWt(gemm_, B, h, p, hc_[l - 1].data() + k * p, 2 * p, P + cw_[l][k], hc_[l].data() + k * h, 2 * h);
    BiasRelu(hc_[l].data(), P + cb_[l], B, 2 * h);
  }
  const int H = hidden_.back();
  const float* last = hc_[L_ - 1].data();
  float* q[2] = {q1_.data(), q2_.data()};
  for (int k = 0; k < 2; ++k) {
    cblas_sgemv(CblasRowMajor, CblasNoTrans, B, H, 1.0f, last + k * H, 2 * H, P + cwo_[k], 1, 0.0f, q[k], 1);
    const float b = P[cbo_ + k];
    for (int r = 0; r < B; ++r) q[k][r] += b;
  }
}

void FusedSac::CriticBackwardWeights(int B) {
  const float* P = critic_.data();
  float* G = critic_g_.data();
  for (const auto& [off, n] : critic_acc_) std::memset(G + off, 0, sizeof(float) * n);
  // Output layer (weight and bias gradients) and the last hidden layer's ReLU
  // backward with its bias gradient, in one pass over the activations.
  TwinOutBackward(hc_[L_ - 1].data(), dhc_[L_ - 1].data(), dq1_.data(), dq2_.data(), P + cwo_[0], P + cwo_[1],
                  G + cwo_[0], G + cwo_[1], G + cb_[L_ - 1], B, hidden_.back());
  for (int r = 0; r < B; ++r) {
    G[cbo_] += dq1_.data()[r];
    G[cbo_ + 1] += dq2_.data()[r];
  }
  for (int l = L_ - 1; l >= 1; --l) {
    const int h = hidden_[l], p = hidden_[l - 1];
    for (int k = 0; k < 2; ++k) {
      GemmDzTX(gemm_, B, h, p, dhc_[l].data() + k * h, 2 * h, hc_[l - 1].data() + k * p, 2 * p, G + cw_[l][k]);
      GemmDzW(gemm_, B, h, p, dhc_[l].data() + k * h, 2 * h, P + cw_[l][k], dhc_[l - 1].data() + k * p, 2 * p);
    }
    ReluBackBias(dhc_[l - 1].data(), hc_[l - 1].data(), G + cb_[l - 1], B, 2 * p);
  }
  const int OA = critic_obs_dim_ + act_dim_;
  GemmDzTX(gemm_, B, 2 * hidden_[0], OA, dhc_[0].data(), 2 * hidden_[0], xc_.data(), OA, G + cw_[0][0]);
}

void FusedSac::CriticBackwardToAction(int B) {
  // The critics are frozen in the actor step: only d loss / d action.
  const float* P = critic_.data();
  TwinOutBackwardToInput(hc_[L_ - 1].data(), dhc_[L_ - 1].data(), dq1_.data(), dq2_.data(), P + cwo_[0],
                         P + cwo_[1], B, hidden_.back());
  for (int l = L_ - 1; l >= 1; --l) {
    const int h = hidden_[l], p = hidden_[l - 1];
    for (int k = 0; k < 2; ++k)
      GemmDzW(gemm_, B, h, p, dhc_[l].data() + k * h, 2 * h, P + cw_[l][k], dhc_[l - 1].data() + k * p, 2 * p);
    ReluBack(dhc_[l - 1].data(), hc_[l - 1].data(), static_cast<size_t>(B) * 2 * p);
  }
  // Only the action columns of the first layer: dA = dZ0 [B x 2H0] * W0[:, O:O+A].
  const int OA = critic_obs_dim_ + act_dim_, H0 = hidden_[0];
  gemm_.Multiply(false, false, B, act_dim_, 2 * H0, dhc_[0].data(), 2 * H0, P + cw_[0][0] + critic_obs_dim_, OA,
                 da_.data(), act_dim_);
}

void FusedSac::ActorBackward(int B) {
  const float* P = actor_.data();
  float* G = actor_g_.data();
  const int A2 = 2 * act_dim_, H = hidden_.back();
  // Heads: weight gradient [2A x H], input gradient, bias gradient.
  GemmDzTX(gemm_, B, A2, H, dheads_.data(), A2, ha_[L_ - 1].data(), H, G + ahw_);
  GemmDzW(gemm_, B, A2, H, dheads_.data(), A2, P + ahw_, dha_[L_ - 1].data(), H);
  for (int l = L_ - 1; l >= 0; --l) {
    const int h = hidden_[l];
    ReluBackBias(dha_[l].data(), ha_[l].data(), G + ab_[l], B, h);
    if (l > 0) {
      const int p = hidden_[l - 1];
      GemmDzTX(gemm_, B, h, p, dha_[l].data(), h, ha_[l - 1].data(), p, G + aw_[l]);
      GemmDzW(gemm_, B, h, p, dha_[l].data(), h, P + aw_[l], dha_[l - 1].data(), p);
    } else {
      GemmDzTX(gemm_, B, h, obs_dim_, dha_[0].data(), h, x_in_, obs_dim_, G + aw_[0]);
    }
  }
}

UpdateStats FusedSac::Update(const Batch& batch) {
  ProfileClock clock(profile_);
  Reserve(batch.size);
  // Draw order: keep mask (only with dropout) and eps for next_obs, then for obs.
  const size_t nm = static_cast<size_t>(batch.size) * obs_dim_, ne = static_cast<size_t>(batch.size) * act_dim_;
  const bool drop = cfg_.dropout > 0.0;
  if (drop) FillKeep(rng_, mask_next_.data(), nm, 1.0 - cfg_.dropout);
  FillNormal(rng_, eps_next_.data(), ne, bm_.data());
  if (drop) FillKeep(rng_, mask_cur_.data(), nm, 1.0 - cfg_.dropout);
  FillNormal(rng_, eps_cur_.data(), ne, bm_.data());
  clock.Lap(&StepProfile::noise);
  return UpdateCore(batch);
}

UpdateStats FusedSac::UpdateWithNoise(const Batch& batch, const UpdateNoise& noise) {
  Reserve(batch.size);
  const size_t nm = static_cast<size_t>(batch.size) * obs_dim_, ne = static_cast<size_t>(batch.size) * act_dim_;
  auto put = [](const std::vector<float>& v, size_t n, float* dst, const char* what) {
    if (v.size() != n)
      throw std::invalid_argument(std::string("UpdateWithNoise: ") + what + " has " + std::to_string(v.size()) +
                                  " values, expected " + std::to_string(n));
    std::copy(v.begin(), v.end(), dst);
  };
  if (cfg_.dropout > 0.0) {
    put(noise.mask_next, nm, mask_next_.data(), "mask_next");
    put(noise.mask_cur, nm, mask_cur_.data(), "mask_cur");
  }
  put(noise.eps_next, ne, eps_next_.data(), "eps_next");
  put(noise.eps_cur, ne, eps_cur_.data(), "eps_cur");
  return UpdateCore(batch);
}

UpdateStats FusedSac::UpdateCore(const Batch& batch) {
  // O: the actor's observation width; C: the critic's (C = O unless asymmetric).
  const int B = batch.size, O = obs_dim_, A = act_dim_, C = critic_obs_dim_, OA = C + A;
  if (batch.obs_dim != O || batch.act_dim != A || batch.critic_width() != C)
    throw std::invalid_argument("FusedSac::Update: batch dimensions differ from the learner's");
  const float* critic_obs = batch.CriticObs();
  const float* critic_next_obs = batch.CriticNextObs();
  const float invB = 1.0f / static_cast<float>(B);
  UpdateStats st;
  // Parameters may have changed since the last update (Import, or the last
  // update's own steps): bf16 copies are remade when first read.
  gemm_.WeightsChanged(actor_.data());
  gemm_.WeightsChanged(critic_.data());
  gemm_.WeightsChanged(target_.data());
  const float alpha = std::exp(log_alpha_);  // this update's entropy coefficient
  st.alpha = alpha;

  // 1. TD target from the target critics (no gradients). Terminations (not
  //    time-limit truncations) stop the bootstrap.
  ActorForward(batch.next_obs.data(), mask_next_.data(), B);
  float* xc = xc_.data();
  for (int r = 0; r < B; ++r) std::memcpy(xc + r * OA, critic_next_obs + r * C, sizeof(float) * C);
  Sample(eps_next_.data(), B, xc + C, OA, /*for_grad=*/false);
  CriticForward(target_.data(), B);
  const float gamma = static_cast<float>(cfg_.gamma);
  for (int r = 0; r < B; ++r) {
    const float next_v = std::min(q1_.data()[r], q2_.data()[r]) - alpha * logp_.data()[r];
    y_.data()[r] = batch.rewards[r] + (1.0f - batch.terminated[r]) * gamma * next_v;
  }

  // 2. Twin-Q loss 0.5 * (mse(q1, y) + mse(q2, y)) and its Adam step.
  for (int r = 0; r < B; ++r) {
    std::memcpy(xc + r * OA, critic_obs + r * C, sizeof(float) * C);
    std::memcpy(xc + r * OA + C, batch.actions.data() + r * A, sizeof(float) * A);
  }
  CriticForward(critic_.data(), B);
  double se1 = 0.0, se2 = 0.0, qsum = 0.0;
  for (int r = 0; r < B; ++r) {
    const float e1 = q1_.data()[r] - y_.data()[r], e2 = q2_.data()[r] - y_.data()[r];
    se1 += static_cast<double>(e1) * e1;
    se2 += static_cast<double>(e2) * e2;
    qsum += q1_.data()[r];
    dq1_.data()[r] = e1 * invB;  // d/dq of 0.5 * mean((q - y)^2) * 2 / 2
    dq2_.data()[r] = e2 * invB;
  }
  st.critic_loss = 0.5 * (se1 + se2) / B;
  st.q_mean = qsum / B;
  CriticBackwardWeights(B);
  ++critic_opt_.step;
  // With step 5's Polyak averaging fused in when it is due (the critics do
  // not change in between).
  const AdamCoeffs ck = MakeAdamCoeffs(critic_opt_.step, cfg_.learning_rate);
  const bool polyak = (num_updates_ + 1) % cfg_.target_update_interval == 0;
  ProfileClock adam_clock(profile_);
  if (polyak) {
    AdamPolyakLoop(critic_.data(), critic_g_.data(), critic_opt_.m.data(), critic_opt_.v.data(), target_.data(),
                   critic_size_, ck, static_cast<float>(1.0 - cfg_.tau), static_cast<float>(cfg_.tau));
  } else {
    AdamLoop(critic_.data(), critic_g_.data(), critic_opt_.m.data(), critic_opt_.v.data(), critic_size_, ck);
  }
  adam_clock.Lap(&StepProfile::adam);
  gemm_.WeightsChanged(critic_.data());  // step 3 reads the updated critics

  // 3. Actor loss mean(alpha logp - min(q1, q2)) through the updated critics,
  //    which are frozen: only d/da flows back through them.
  ActorForward(batch.obs.data(), mask_cur_.data(), B);
  Sample(eps_cur_.data(), B, xc + C, OA, /*for_grad=*/true);  // xc = [critic obs, a_pi]
  CriticForward(critic_.data(), B);
  double aloss = 0.0, lsum = 0.0;
  for (int r = 0; r < B; ++r) {
    const float a = q1_.data()[r], b = q2_.data()[r];
    aloss += alpha * logp_.data()[r] - std::min(a, b);
    lsum += logp_.data()[r];
    // torch.minimum's gradient: to the smaller side, half to each when equal.
    const float g1 = a < b ? 1.0f : (a == b ? 0.5f : 0.0f);
    dq1_.data()[r] = -g1 * invB;
    dq2_.data()[r] = -(1.0f - g1) * invB;
  }
  st.actor_loss = aloss / B;
  st.entropy = -lsum / B;
  CriticBackwardToAction(B);
  // Through tanh and the log prob: d logp/du = 2 tanh(u), d logp/d ls = -1
  // (eps fixed), du/d ls = exp(ls) eps; zero outside the log-std clamp.
  const float c = alpha * invB;
  float* dh = dheads_.data();
  for (int r = 0; r < B; ++r) {
    for (int i = 0; i < A; ++i) {
      const float a = xc[r * OA + C + i];
      const float du = da_.data()[r * A + i] * (1.0f - a * a) + c * 2.0f * a;
      dh[r * 2 * A + i] = du;
      dh[r * 2 * A + A + i] = in_range_.data()[r * A + i] * (du * std_eps_.data()[r * A + i] - c);
    }
  }
  {
    float* G = actor_g_.data();
    for (const auto& [off, n] : actor_acc_) std::memset(G + off, 0, sizeof(float) * n);
    float* gb = G + ahb_;
    for (int r = 0; r < B; ++r)
      for (int j = 0; j < 2 * A; ++j) gb[j] += dh[r * 2 * A + j];
  }
  ActorBackward(B);
  ++actor_opt_.step;
  adam_clock = ProfileClock(profile_);
  AdamLoop(actor_.data(), actor_g_.data(), actor_opt_.m.data(), actor_opt_.v.data(), actor_size_,
           MakeAdamCoeffs(actor_opt_.step, cfg_.learning_rate));
  adam_clock.Lap(&StepProfile::adam);

  // 4. Temperature: loss -mean(log_alpha (logp + target_entropy)); a fixed
  // entropy coefficient (sac.ent_coef) skips it.
  if (!cfg_.ent_coef) {
    const double mean_lt = lsum / B + target_entropy_;
    st.alpha_loss = -static_cast<double>(log_alpha_) * mean_lt;
    const float g = static_cast<float>(-mean_lt);
    ++la_step_;
    float p[1] = {log_alpha_};
    AdamLoop(p, &g, &la_m_, &la_v_, 1, MakeAdamCoeffs(la_step_, cfg_.learning_rate));
    log_alpha_ = p[0];
  }

  // 5. Polyak averaging of the target critics: done with the critics' Adam step above.
  ++num_updates_;
  return st;
}

std::vector<float> FusedSac::ToTorch(const float* fused, const std::vector<Segment>& segs, size_t n) const {
  std::vector<float> out(n);
  for (const Segment& s : segs) std::copy_n(fused + s.fused_off, s.n, out.data() + s.torch_off);
  return out;
}

void FusedSac::FromTorch(const std::vector<float>& t, const std::vector<Segment>& segs, size_t n, float* fused,
                         const char* what) const {
  if (t.size() != n)
    throw std::invalid_argument(std::string("SacState.") + what + " has " + std::to_string(t.size()) +
                                " values; this learner has " + std::to_string(n));
  for (const Segment& s : segs) std::copy_n(t.data() + s.torch_off, s.n, fused + s.fused_off);
}

SacState FusedSac::ExportState() const {
  SacState s;
  s.actor = ToTorch(actor_.data(), actor_segs_, actor_torch_size_);
  s.critic = ToTorch(critic_.data(), critic_segs_, critic_torch_size_);
  s.critic_target = ToTorch(target_.data(), critic_segs_, critic_torch_size_);
  s.actor_opt = {ToTorch(actor_opt_.m.data(), actor_segs_, actor_torch_size_),
                 ToTorch(actor_opt_.v.data(), actor_segs_, actor_torch_size_), actor_opt_.step};
  s.critic_opt = {ToTorch(critic_opt_.m.data(), critic_segs_, critic_torch_size_),
                  ToTorch(critic_opt_.v.data(), critic_segs_, critic_torch_size_), critic_opt_.step};
  s.log_alpha = log_alpha_;
  s.alpha_opt = {{la_m_}, {la_v_}, la_step_};
  s.num_updates = num_updates_;
  return s;
}

void FusedSac::ImportState(const SacState& s) {
  FromTorch(s.actor, actor_segs_, actor_torch_size_, actor_.data(), "actor");
  FromTorch(s.critic, critic_segs_, critic_torch_size_, critic_.data(), "critic");
  FromTorch(s.critic_target, critic_segs_, critic_torch_size_, target_.data(), "critic_target");
  gemm_.WeightsChanged(actor_.data());  // bf16 copies follow the imported values
  gemm_.WeightsChanged(critic_.data());
  gemm_.WeightsChanged(target_.data());
  FromTorch(s.actor_opt.m, actor_segs_, actor_torch_size_, actor_opt_.m.data(), "actor_opt.m");
  FromTorch(s.actor_opt.v, actor_segs_, actor_torch_size_, actor_opt_.v.data(), "actor_opt.v");
  FromTorch(s.critic_opt.m, critic_segs_, critic_torch_size_, critic_opt_.m.data(), "critic_opt.m");
  FromTorch(s.critic_opt.v, critic_segs_, critic_torch_size_, critic_opt_.v.data(), "critic_opt.v");
  if (s.alpha_opt.m.size() != 1 || s.alpha_opt.v.size() != 1)
    throw std::invalid_argument("SacState.alpha_opt must hold one value");
  actor_opt_.step = s.actor_opt.step;
  critic_opt_.step = s.critic_opt.step;
  log_alpha_ = s.log_alpha;
  la_m_ = s.alpha_opt.m[0];
  la_v_ = s.alpha_opt.v[0];
  la_step_ = s.alpha_opt.step;
  num_updates_ = s.num_updates;
}

std::string FusedSac::GeneratorState() const {
  const Rng::State st = rng_.state();
  return std::string(reinterpret_cast<const char*>(st.data()), sizeof(st));
}

void FusedSac::SetGeneratorState(const std::string& bytes) {
  Rng::State st;
  if (bytes.size() != sizeof(st)) {
    throw std::invalid_argument("fused generator state must be " + std::to_string(sizeof(st)) + " bytes, got " +
                                std::to_string(bytes.size()));
  }
  std::memcpy(st.data(), bytes.data(), sizeof(st));
  rng_.set_state(st);
}

}  // namespace obspace
