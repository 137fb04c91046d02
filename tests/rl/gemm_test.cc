// The fused engine's GEMM layer (rl/gemm.h): every transpose and stride the
// engine uses gives cblas_sgemm's product on oneDNN fp32 (to float
// rounding) and exactly on OpenBLAS; bf16 stays within bf16's rounding per
// layer and moves a full SAC update the way fp32 does; bf16 is refused on a
// CPU without bf16 units (OBSPACE_HIDE_BF16=1 stands in for one) and with
// OpenBLAS. The bf16 checks skip, saying so, where the CPU has no bf16 units.
#include "obspace/rl/gemm.h"

#include <cblas.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

#include "common/backend_util.h"
#include "obspace/rl/fused_sac.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

std::vector<float> Random(Rng& rng, size_t n) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(rng.Normal());
  return v;
}

// The reference: cblas_sgemm with alpha 1, beta 0.
std::vector<float> Reference(bool ta, bool tb, int M, int N, int K, const std::vector<float>& A, int lda,
                             const std::vector<float>& B, int ldb, int ldc) {
  std::vector<float> C(static_cast<size_t>(M) * ldc, 0.0f);
  cblas_sgemm(CblasRowMajor, ta ? CblasTrans : CblasNoTrans, tb ? CblasTrans : CblasNoTrans, M, N, K, 1.0f, A.data(),
              lda, B.data(), ldb, 0.0f, C.data(), ldc);
  return C;
}

// Relative Frobenius error of C against R on the M x N block (row stride ldc).
double RelativeError(const std::vector<float>& C, const std::vector<float>& R, int M, int N, int ldc) {
  double num = 0.0, den = 0.0;
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < N; ++j) {
      const double d = C[static_cast<size_t>(i) * ldc + j] - R[static_cast<size_t>(i) * ldc + j];
      num += d * d;
      den += static_cast<double>(R[static_cast<size_t>(i) * ldc + j]) * R[static_cast<size_t>(i) * ldc + j];
    }
  return std::sqrt(num / den);
}

struct Shape {
  bool ta, tb;
  int M, N, K;
  int pad;  // extra columns in every row stride (the engine's column blocks)
};

// The products the engine makes: forward (X W^T), input gradient (dZ W),
// weight gradient (dZ^T X), each with padded strides too.
const Shape kShapes[] = {{false, true, 256, 256, 17, 0},  {false, true, 256, 64, 64, 64},
                         {false, false, 256, 17, 256, 0}, {false, false, 128, 64, 64, 64},
                         {true, false, 256, 14, 256, 0},  {true, false, 64, 64, 128, 64},
                         {false, true, 1, 6, 256, 0},     {false, false, 256, 3, 512, 0}};

void CheckShapes(GemmKernel kernel, GemmPrecision precision, double tolerance) {
  Gemm g(kernel, precision);
  Rng rng(7);
  for (const Shape& s : kShapes) {
    const int a_rows = s.ta ? s.K : s.M, a_cols = s.ta ? s.M : s.K;
    const int b_rows = s.tb ? s.N : s.K, b_cols = s.tb ? s.K : s.N;
    const int lda = a_cols + s.pad, ldb = b_cols + s.pad, ldc = s.N + s.pad;
    const auto A = Random(rng, static_cast<size_t>(a_rows) * lda), B = Random(rng, static_cast<size_t>(b_rows) * ldb);
    const auto R = Reference(s.ta, s.tb, s.M, s.N, s.K, A, lda, B, ldb, ldc);
    for (int rep = 0; rep < 2; ++rep) {  // the second call reuses the primitive
      std::vector<float> C(static_cast<size_t>(s.M) * ldc, 0.0f);
      g.Multiply(s.ta, s.tb, s.M, s.N, s.K, A.data(), lda, B.data(), ldb, C.data(), ldc);
      const double err = RelativeError(C, R, s.M, s.N, ldc);
      EXPECT_LE(err, tolerance) << GemmKernelName(kernel) << "-" << GemmPrecisionName(precision) << " " << s.M << "x"
                                << s.N << "x" << s.K << " ta " << s.ta << " tb " << s.tb << " pad " << s.pad;
      if (kernel == GemmKernel::kOpenBlas) {
        EXPECT_EQ(C, R);
      }
      // Not vacuous: bf16 does round (fp32 kernels may agree exactly).
      if (precision == GemmPrecision::kBf16 && s.K >= 17) {
        EXPECT_GT(err, 1e-5);
      }
    }
  }
}

TEST(Gemm, OpenBlasIsCblasSgemm) { CheckShapes(GemmKernel::kOpenBlas, GemmPrecision::kFp32, 0.0); }

TEST(Gemm, OneDnnFp32MatchesCblasToFloatRounding) {
  CheckShapes(GemmKernel::kOneDnn, GemmPrecision::kFp32, 1e-6);
  Gemm g(GemmKernel::kOneDnn, GemmPrecision::kFp32);
  EXPECT_NE(g.Isa().find(':'), std::string::npos) << "the implementation oneDNN picked is named: " << g.Isa();
  std::printf("oneDNN fp32 picked %s\n", g.Isa().c_str());
}

TEST(Gemm, Bf16StaysWithinItsRoundingPerLayer) {
  if (CpuBf16Units().empty()) GTEST_SKIP() << "this CPU has " << CpuMatrixUnits() << ": no bf16 units to test";
  // bf16 keeps 8 significant bits: each input is off by at most 2^-9
  // relatively, so a product's relative error is about 2^-8 / sqrt(...) at
  // most; 1e-2 leaves room, a wrong layout or a missed conversion is O(1).
  CheckShapes(GemmKernel::kOneDnn, GemmPrecision::kBf16, 1e-2);
  Gemm g(GemmKernel::kOneDnn, GemmPrecision::kBf16);
  EXPECT_NE(g.Isa().find("bf16"), std::string::npos) << g.Isa();
  std::printf("oneDNN bf16 picked %s on %s\n", g.Isa().c_str(), CpuBf16Units().c_str());
}

// A dense B operand inside a shadowed parameter array is read from its bf16
// copy: the same bits as converting B at the call, for every shape and
// stride; after WeightsChanged the copy follows new values, and without it
// the copy stays as it was (which is why the engine says so after each
// change). A strided B (row stride wider than the row) is converted at the
// call, so it always follows.
TEST(Gemm, Bf16WeightShadowGivesTheSameBits) {
  if (CpuBf16Units().empty()) GTEST_SKIP() << "this CPU has " << CpuMatrixUnits() << ": no bf16 units to test";
  Rng rng(11);
  // The engine's shapes, and a strided block at an odd offset (the critic's
  // action columns: 256 x 3 x 512 with row stride 14).
  std::vector<Shape> shapes(std::begin(kShapes), std::end(kShapes));
  shapes.push_back({false, false, 256, 3, 512, 11});
  for (const Shape& s : shapes) {
    const int a_rows = s.ta ? s.K : s.M, a_cols = s.ta ? s.M : s.K;
    const int b_rows = s.tb ? s.N : s.K, b_cols = s.tb ? s.K : s.N;
    const int lda = a_cols + s.pad, ldb = b_cols + s.pad, ldc = s.N + s.pad;
    const auto A = Random(rng, static_cast<size_t>(a_rows) * lda);
    // B sits at an offset inside a larger parameter array, as the engine's do.
    const size_t off = s.pad == 11 ? 11 : 48, nb = static_cast<size_t>(b_rows) * ldb;
    std::vector<float> params = Random(rng, off + nb + 32);
    Gemm plain(GemmKernel::kOneDnn, GemmPrecision::kBf16), shadowed(GemmKernel::kOneDnn, GemmPrecision::kBf16);
    shadowed.ShadowWeights(params.data(), params.size());
    auto product = [&](Gemm& g) {
      std::vector<float> C(static_cast<size_t>(s.M) * ldc, 0.0f);
      g.Multiply(s.ta, s.tb, s.M, s.N, s.K, A.data(), lda, params.data() + off, ldb, C.data(), ldc);
      return C;
    };
    const std::string what = std::to_string(s.M) + "x" + std::to_string(s.N) + "x" + std::to_string(s.K) +
                             " ta " + std::to_string(s.ta) + " tb " + std::to_string(s.tb) + " pad " +
                             std::to_string(s.pad);
    EXPECT_EQ(product(shadowed), product(plain)) << what;
    const std::vector<float> before = product(shadowed);
    for (size_t i = off; i < off + nb; ++i) params[i] = -2.0f * params[i] + 0.5f;
    if (s.pad == 0) {
      EXPECT_EQ(product(shadowed), before) << "no WeightsChanged: the copy is the old one, " << what;
    } else {
      // A strided B is never read from the copy: converted at the call.
      EXPECT_EQ(product(shadowed), product(plain)) << "strided B converted at the call, " << what;
    }
    shadowed.WeightsChanged(params.data());
    const std::vector<float> after = product(shadowed);
    EXPECT_EQ(after, product(plain)) << what;
    EXPECT_NE(after, before) << what;
  }
}

// Cosine of the parameter changes of two engines from the same state.
double UpdateCosine(const std::vector<float>& before, const std::vector<float>& a, const std::vector<float>& b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < before.size(); ++i) {
    const double da = a[i] - before[i], db = b[i] - before[i];
    ab += da * db;
    aa += da * da;
    bb += db * db;
  }
  return ab / std::sqrt(aa * bb);
}

TEST(Gemm, Bf16UpdateMovesLikeFp32) {
  if (CpuBf16Units().empty()) GTEST_SKIP() << "this CPU has " << CpuMatrixUnits() << ": no bf16 units to test";
  SacConfig cfg;
  cfg.hidden = {256, 256};
  cfg.learning_rate = 1e-3;
  SacConfig bf = cfg;
  bf.precision = "bf16";
  FusedSac f32(cfg, 11, 3, 1), b16(bf, 11, 3, 1);
  const SacState before = f32.ExportState();
  Rng rng(3);
  // After one update Adam's step is about lr * sign(g), so the cosine is
  // close to the share of gradient signs bf16 keeps.
  auto check = [&](const char* when) {
    const SacState a = f32.ExportState(), b = b16.ExportState();
    const double actor = UpdateCosine(before.actor, a.actor, b.actor);
    const double critic = UpdateCosine(before.critic, a.critic, b.critic);
    std::printf("bf16 vs fp32, %s: cosine actor %.4f critic %.4f\n", when, actor, critic);
    EXPECT_GT(actor, 0.9) << when;
    EXPECT_GT(critic, 0.9) << when;
  };
  for (int k = 0; k < 5; ++k) {
    const Batch batch = testing_util::RandomBatch(rng, 256, 11, 3);
    f32.Update(batch);
    b16.Update(batch);
    if (k == 0) check("1 update");
  }
  check("5 updates");
  const SacState a = f32.ExportState(), b = b16.ExportState();
  // Not vacuous: the two did not run the same arithmetic.
  EXPECT_NE(a.critic, b.critic);
}

TEST(Gemm, Bf16IsRefusedWithoutBf16UnitsAndOnOpenBlas) {
  EXPECT_THROW(Gemm(GemmKernel::kOpenBlas, GemmPrecision::kBf16), std::invalid_argument);
  ::setenv("OBSPACE_HIDE_BF16", "1", 1);
  try {
    Gemm g(GemmKernel::kOneDnn, GemmPrecision::kBf16);
    ADD_FAILURE() << "bf16 accepted on a CPU taken to have no bf16 units";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("needs a CPU with AMX-BF16 or AVX512-BF16; this one has "), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_EQ(CpuBf16Units(), "");
  ::unsetenv("OBSPACE_HIDE_BF16");
  EXPECT_NO_THROW(Gemm(GemmKernel::kOneDnn, GemmPrecision::kFp32));
  EXPECT_THROW(ParseGemmKernel("mkl"), std::invalid_argument);
  EXPECT_THROW(ParseGemmPrecision("fp16"), std::invalid_argument);
}

}  // namespace
}  // namespace obspace
