// SAC update throughput of both learner backends (torch: LibTorch autograd;
// fused: hand-written update over OpenBLAS) against the single-thread sgemm
// roofline, measured in the same run, and end-to-end training steps/s.
//
//   build/bench/sac_bench [updates=300] [train_steps=3000] [--both] [--engine] [--profile]
//
// --engine runs only the last section: the GEMM kernels' peak rates and
// end-to-end training steps/s of openblas-fp32, onednn-fp32 and onednn-bf16,
// ending with the `engine:` line (docs/performance.md).
// --profile runs only a profile of train_steps training steps of each path:
// microseconds per step in env stepping, acting, replay, and the update
// split into matrix products, bf16 conversions, Adam, noise and the other
// elementwise work (rl/step_profile.h).
// --both runs everything again in a second process with OPENBLAS_CORETYPE
// and OPENBLAS_L2_SIZE unset (OpenBLAS's own kernel choice for this CPU).
//
// FLOPs of one update are those of its matmuls (2*B*in*out per product) for
// the standard SAC update: target actor + twin target critics forward; twin
// critic forward + weight and input gradients; actor forward, critic forward
// and backward to the action, actor weight and input gradients. "standard"
// also counts the critic weight gradients of the actor step (what a plain
// autograd loop computes, and what the 635 / 44 MFLOP count); the
// obspace update skips them, so "needed" is the smaller count (the one the
// fused backend's targets use).
#include <cblas.h>
#include <unistd.h>
#include <fmt/core.h>

#include <dnnl.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "obspace/rl/backend.h"
#include "obspace/rl/fused_sac.h"
#include "obspace/rl/gemm.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/lockstep.h"
#include "obspace/rl/runtime.h"
#include "obspace/torch/torch_backend.h"
#include "obspace/torch/torch_sac.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Best single-thread rate (GFLOP/s) of `product(a, b, c)` on m x n x k.
template <typename Product>
double BestRate(int m, int n, int k, Product product) {
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f),
      c(static_cast<size_t>(m) * n, 0.0f);
  double best = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const int iters = std::max(1, static_cast<int>(2e9 / (2.0 * m * n * k)));
    const auto t0 = Clock::now();
    for (int i = 0; i < iters; ++i) product(a.data(), b.data(), c.data());
    best = std::max(best, 2.0 * m * n * k * iters / Seconds(t0) / 1e9);
  }
  return best;
}

// Best single-thread sgemm rate (GFLOP/s).
double SgemmRate(int m, int n, int k) {
  return BestRate(m, n, k, [&](const float* a, const float* b, float* c) {
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, m, n, k, 1.0f, a, k, b, n, 0.0f, c, n);
  });
}

// Best single-thread rate (GFLOP/s) of obspace's GEMM layer at m x n x k
// (C = A B^T, as the forward products): oneDNN fp32 or bf16, conversions
// of the fp32 operands to bf16 included.
double LayerRate(const std::string& gemm, const std::string& precision, int m, int n, int k) {
  obspace::Gemm g(obspace::ParseGemmKernel(gemm), obspace::ParseGemmPrecision(precision));
  return BestRate(m, n, k, [&](const float* a, const float* b, float* c) { g.Multiply(false, true, m, n, k, a, k, b, k, c, n); });
}

// Best single-thread rate (GFLOP/s) of S independent m x n x k products
// (C_s = A_s B_s^T) made as one batched oneDNN matmul ([S, m, k] x [S, k, n]),
// operands already in the precision (no conversions): what stacking S
// seeds' products into one call could gain over S calls (S = 1).
double BatchedRate(const std::string& precision, int S, int m, int n, int k) {
  using dt = dnnl::memory::data_type;
  const dt t = precision == "bf16" ? dt::bf16 : dt::f32;
  dnnl::engine eng(dnnl::engine::kind::cpu, 0);
  dnnl::stream strm(eng);
  const dnnl::memory::desc a_md({S, m, k}, t, dnnl::memory::dims{m * k, k, 1});
  const dnnl::memory::desc b_md({S, k, n}, t, dnnl::memory::dims{n * k, 1, k});  // B^T: each B_s is n x k row-major
  const dnnl::memory::desc c_md({S, m, n}, dt::f32, dnnl::memory::dims{m * n, n, 1});
  dnnl::primitive_attr attr;
  attr.set_fpmath_mode(dnnl::fpmath_mode::strict);
  const dnnl::matmul mm(dnnl::matmul::primitive_desc(dnnl::matmul::desc(a_md, b_md, c_md), attr, eng));
  dnnl::memory a(a_md, eng), b(b_md, eng), c(c_md, eng);
  // Any finite values: bf16 1.0 is 0x3f80, fp32 0.5.
  if (t == dt::bf16) {
    std::fill_n(static_cast<uint16_t*>(a.get_data_handle()), static_cast<size_t>(S) * m * k, uint16_t{0x3f80});
    std::fill_n(static_cast<uint16_t*>(b.get_data_handle()), static_cast<size_t>(S) * k * n, uint16_t{0x3f80});
  } else {
    std::fill_n(static_cast<float*>(a.get_data_handle()), static_cast<size_t>(S) * m * k, 0.5f);
    std::fill_n(static_cast<float*>(b.get_data_handle()), static_cast<size_t>(S) * k * n, 0.5f);
  }
  double best = 0.0;
  const double flop = 2.0 * S * m * n * k;
  for (int rep = 0; rep < 5; ++rep) {
    const int iters = std::max(1, static_cast<int>(2e9 / flop));
    const auto t0 = Clock::now();
    for (int i = 0; i < iters; ++i) mm.execute(strm, {{DNNL_ARG_SRC, a}, {DNNL_ARG_WEIGHTS, b}, {DNNL_ARG_DST, c}});
    strm.wait();
    best = std::max(best, flop * iters / Seconds(t0) / 1e9);
  }
  return best;
}

// What oneDNN picked for the SAC shapes at `precision` ("brg:avx512_core").
std::string OneDnnIsa(const std::string& precision) {
  return obspace::Gemm(obspace::GemmKernel::kOneDnn, obspace::ParseGemmPrecision(precision)).Isa();
}

struct Flops {
  double standard = 0.0, needed = 0.0;
};

Flops UpdateFlops(int B, int obs, int act, const std::vector<int>& hidden) {
  auto layers = [&](int in, int out_last, bool two_heads) {
    std::vector<std::pair<int, int>> l;
    int prev = in;
    for (int h : hidden) {
      l.push_back({prev, h});
      prev = h;
    }
    l.push_back({prev, out_last});
    if (two_heads) l.push_back({prev, out_last});
    return l;
  };
  auto mm = [&](const std::vector<std::pair<int, int>>& l, size_t skip_first) {
    double f = 0.0;
    for (size_t i = skip_first; i < l.size(); ++i) f += 2.0 * B * l[i].first * l[i].second;
    return f;
  };
  const auto A = layers(obs, act, true);
  const auto C = layers(obs + act, 1, false);
  const double fa = mm(A, 0), fc = mm(C, 0);
  const double target = fa + 2 * fc;
  const double critic = 2 * (fc + fc + mm(C, 1));
  const double actor = fa + 2 * (fc + mm(C, 0)) + fa + mm(A, 1);
  Flops f;
  f.needed = target + critic + actor;
  f.standard = f.needed + 2 * fc;  // critic weight gradients in the actor step
  return f;
}

// A random minibatch: observations and actions in [-1, 1], rewards in
// [0, 1], 5% terminations.
obspace::Batch BenchBatch(obspace::Rng& rng, int rows, int obs, int act) {
  obspace::Batch b;
  b.Resize(rows, obs, act);
  for (float& v : b.obs) v = static_cast<float>(rng.Uniform(-1, 1));
  for (float& v : b.next_obs) v = static_cast<float>(rng.Uniform(-1, 1));
  for (float& v : b.actions) v = static_cast<float>(rng.Uniform(-1, 1));
  for (float& v : b.rewards) v = static_cast<float>(rng.Uniform(0, 1));
  for (float& v : b.terminated) v = rng.Uniform01() < 0.05 ? 1.0f : 0.0f;
  return b;
}

double UpdatesPerSecond(const std::string& backend, int obs, int act, const std::vector<int>& hidden, int updates,
                         const std::string& gemm = "openblas", const std::string& precision = "fp32") {
  obspace::SacConfig cfg;
  cfg.backend = backend;
  cfg.gemm = gemm;
  cfg.precision = precision;
  cfg.hidden = hidden;
  cfg.learning_rate = 3e-4;
  const auto owned = obspace::MakeSacBackend(cfg, obs, act, 1);
  obspace::SacBackend& sac = *owned;
  obspace::Rng rng(2);
  const obspace::Batch batch = BenchBatch(rng, cfg.batch_size, obs, act);
  for (int i = 0; i < 20; ++i) sac.Update(batch);  // warm up allocator and caches
  double best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    for (int i = 0; i < updates; ++i) sac.Update(batch);
    best = std::max(best, updates / Seconds(t0));
  }
  return best;
}

// Updates/s of S fused agents together (seeds 1..S, each its own minibatch)
// updated in lockstep, update i of every agent before update i + 1 of any:
// the seed-updates one core delivers, to compare with one agent's updates/s.
double LockstepUpdatesPerSecond(int S, int obs, int act, const std::vector<int>& hidden, int updates) {
  obspace::SacConfig cfg;
  cfg.backend = "fused";
  cfg.gemm = "openblas";
  cfg.hidden = hidden;
  cfg.learning_rate = 3e-4;
  std::vector<std::unique_ptr<obspace::SacBackend>> agents;
  std::vector<obspace::Batch> batches(S);
  obspace::Rng rng(2);
  for (int s = 0; s < S; ++s) {
    agents.push_back(obspace::MakeSacBackend(cfg, obs, act, 1 + s));
    batches[s] = BenchBatch(rng, cfg.batch_size, obs, act);
  }
  for (int i = 0; i < 20; ++i)
    for (int s = 0; s < S; ++s) agents[s]->Update(batches[s]);
  double best = 0.0;
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = Clock::now();
    for (int i = 0; i < updates; ++i)
      for (int s = 0; s < S; ++s) agents[s]->Update(batches[s]);
    best = std::max(best, static_cast<double>(S) * updates / Seconds(t0));
  }
  return best;
}

double ActLatencyUs(const std::string& backend, int obs, int act, const std::vector<int>& hidden) {
  obspace::SacConfig cfg;
  cfg.backend = backend;
  cfg.gemm = "openblas";
  cfg.hidden = hidden;
  const auto owned = obspace::MakeSacBackend(cfg, obs, act, 1);
  obspace::SacBackend& sac = *owned;
  std::vector<float> o(obs, 0.1f), a(act);
  obspace::Rng rng(1);
  const int n = 20000;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) sac.Act(o, false, rng, a);
  return 1e6 * Seconds(t0) / n;
}

double TorchActLatencyUs(int obs, int act, const std::vector<int>& hidden) {
  obspace::SacConfig cfg;
  cfg.hidden = hidden;
  obspace::TorchSac sac(cfg, obs, act, 1);
  auto o = torch::full({1, obs}, 0.1f);
  const int n = 5000;
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    auto [mean, ls] = sac.ActorForwardEval(o);
    (void)torch::tanh(mean).data_ptr<float>();
  }
  return 1e6 * Seconds(t0) / n;
}

// A training run of the benchmarks: OAI, learning from step 100, no
// evaluation, log or checkpoint.
obspace::TrainConfig BenchTrainConfig(const std::string& backend, const std::string& task,
                                      const std::vector<int>& hidden, int64_t total_steps, uint64_t seed,
                                      const std::string& gemm, const std::string& precision) {
  obspace::TrainConfig cfg;
  cfg.sac.backend = backend;
  cfg.sac.gemm = gemm;
  cfg.sac.precision = precision;
  cfg.task = task;
  cfg.space = obspace::ParseSpaceSpec("oai");
  cfg.seed = seed;
  cfg.total_steps = total_steps;
  cfg.eval_freq = 0;
  cfg.test_episodes = 0;
  cfg.log_interval = 1000000;
  cfg.checkpoint_freq = 0;
  cfg.sac.hidden = hidden;
  cfg.sac.learning_starts = 100;
  return cfg;
}

// Training steps/s after learning_starts: the best of three segments of
// `steps` steps, the same statistic as UpdatesPerSecond's best of three (a
// single measurement would compare a VM's slow moments against its fast ones).
// With S > 1, S learners (seeds 0..S-1) train in lockstep and the rate counts
// all members' steps together (segments of `steps` steps per member, marked
// by the member that steps last).
double TrainStepsPerSecond(const std::string& backend, const std::string& task, const std::vector<int>& hidden,
                           int steps, int S = 1, const std::string& gemm = "openblas",
                           const std::string& precision = "fp32") {
  constexpr int kWarm = 200;
  std::vector<std::unique_ptr<obspace::SacLearner>> learners;
  for (int s = 0; s < S; ++s) {
    learners.push_back(std::make_unique<obspace::SacLearner>(
        BenchTrainConfig(backend, task, hidden, kWarm + 3 * steps, s, gemm, precision)));
  }
  struct Segments : obspace::TrainCallback {
    int warm, steps;
    std::vector<Clock::time_point> marks;
    bool OnStep(int64_t step) override {
      if (step >= warm && (step - warm) % steps == 0) marks.push_back(Clock::now());
      return true;
    }
  } seg;
  seg.warm = kWarm;
  seg.steps = steps;
  std::vector<obspace::LockstepMember> members;
  for (int s = 0; s < S; ++s) members.push_back({learners[s].get(), s == S - 1 ? &seg : nullptr});
  obspace::LearnLockstep(members);  // one member: exactly Learn()
  double best = 0.0;
  for (size_t i = 1; i < seg.marks.size(); ++i) {
    best = std::max(best, static_cast<double>(S) * steps /
                              std::chrono::duration<double>(seg.marks[i] - seg.marks[i - 1]).count());
  }
  return best;
}

// Training steps/s of one learner per path (kernel, precision) on the same
// task and seed, measured in turns: a segment of `steps` steps of each path,
// then the next round, five rounds, the best segment of each path. Turns
// spread this VM's slow and fast moments over every path alike, which
// sequential measurements (all of one path, then the next) do not.
std::vector<double> InterleavedStepsPerSecond(const std::string& task, const std::vector<int>& hidden, int steps,
                                              const std::vector<std::pair<std::string, std::string>>& paths) {
  constexpr int kWarm = 200, kRounds = 5;
  std::vector<std::unique_ptr<obspace::SacLearner>> learners;
  for (const auto& [gemm, precision] : paths) {
    learners.push_back(std::make_unique<obspace::SacLearner>(
        BenchTrainConfig("fused", task, hidden, kWarm + kRounds * steps, 0, gemm, precision)));
    learners.back()->set_progress(false);
    learners.back()->BeginLearn();
    for (int t = 0; t < kWarm; ++t) learners.back()->Step();
  }
  std::vector<double> best(paths.size(), 0.0);
  for (int round = 0; round < kRounds; ++round) {
    for (size_t p = 0; p < paths.size(); ++p) {
      const auto t0 = Clock::now();
      for (int t = 0; t < steps; ++t) learners[p]->Step();
      best[p] = std::max(best[p], steps / Seconds(t0));
    }
  }
  for (auto& l : learners) l->EndLearn();
  return best;
}

// A profile of `steps` training steps after learning_starts (and 200 steps
// of warm-up): where each step's time goes, by phase (rl/step_profile.h).
obspace::StepProfile ProfileSteps(const std::string& task, const std::vector<int>& hidden, int steps,
                                  const std::string& gemm, const std::string& precision) {
  obspace::SacLearner learner(BenchTrainConfig("fused", task, hidden, 300 + steps, 0, gemm, precision));
  learner.set_progress(false);
  obspace::StepProfile prof;
  learner.BeginLearn();
  for (int t = 0; t < 300; ++t) learner.Step();
  learner.set_profile(&prof);
  while (learner.Step()) {
  }
  learner.set_profile(nullptr);
  learner.EndLearn();
  return prof;
}

// The profile table: microseconds per training step by phase, and each
// phase's share of the step, for the three paths of each case.
void PrintProfile(const std::string& name, const std::string& task, const std::vector<int>& hidden, int steps,
                  bool has_bf16) {
  fmt::print("\n{:<18} {:>7} {:>7} {:>7} {:>7} | {:>7} {:>7} {:>7} {:>7} {:>7} | {:>7} {:>7}  {}\n",
             fmt::format("profile {}", name), "step us", "env", "act", "replay", "update", "gemm", "convert", "adam",
             "other", "noise", "rest", "(us per training step)");
  for (const auto& [gemm, precision] : std::vector<std::pair<std::string, std::string>>{
           {"openblas", "fp32"}, {"onednn", "fp32"}, {"onednn", "bf16"}}) {
    if (precision == "bf16" && !has_bf16) continue;
    const obspace::StepProfile p = ProfileSteps(task, hidden, steps, gemm, precision);
    const double n = static_cast<double>(p.steps), us = 1e6 / n;
    const double total = p.act + p.env + p.store + p.sample + p.update + p.rest;
    const double other = p.update - p.gemm - p.convert - p.adam - p.noise;
    fmt::print("{:<18} {:>7.0f} {:>7.1f} {:>7.1f} {:>7.1f} | {:>7.0f} {:>7.0f} {:>7.1f} {:>7.1f} {:>7.1f} | {:>7.1f} {:>7.1f}\n",
               gemm + "-" + precision, total * us, p.env * us, p.act * us, (p.store + p.sample) * us, p.update * us,
               p.gemm * us, p.convert * us, p.adam * us, other * us, p.noise * us, p.rest * us);
    fmt::print("{:<18} {:>7} {:>6.1f}% {:>6.1f}% {:>6.1f}% | {:>6.1f}% {:>6.1f}% {:>6.1f}% {:>6.1f}% {:>6.1f}% | {:>6.1f}% {:>6.1f}%\n",
               "  share", "", 100 * p.env / total, 100 * p.act / total, 100 * (p.store + p.sample) / total,
               100 * p.update / total, 100 * p.gemm / total, 100 * p.convert / total, 100 * p.adam / total,
               100 * other / total, 100 * p.noise / total, 100 * p.rest / total);
  }
}

}  // namespace

int main(int argc, char** argv) {
  obspace::RegisterTorchBackend();
  // --both: after this run, run again with OPENBLAS_CORETYPE and
  // OPENBLAS_L2_SIZE unset (OpenBLAS reads them when it loads, so that is a
  // second process: this program re-executed).
  std::vector<char*> args;
  bool both = false, engine_only = false, profile_only = false;
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::string(argv[i]) == "--both") {
      both = true;
    } else if (i > 0 && std::string(argv[i]) == "--engine") {
      engine_only = true;
    } else if (i > 0 && std::string(argv[i]) == "--profile") {
      profile_only = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  const int n = static_cast<int>(args.size());
  const int updates = n > 1 ? std::atoi(args[1]) : 300;
  const int train_steps = n > 2 ? std::atoi(args[2]) : 3000;
  if (updates < 1 || train_steps < 1 || n > 3) {
    fmt::print(stderr, "usage: sac_bench [updates>=1] [train_steps>=1] [--both] [--engine] [--profile]\n");
    return 2;
  }
  const bool rerun = both && (std::getenv("OPENBLAS_CORETYPE") || std::getenv("OPENBLAS_L2_SIZE"));
  const obspace::RuntimeInfo rt = obspace::ConfigureRuntime(1);
  const char* ct = std::getenv("OPENBLAS_CORETYPE");
  fmt::print("BLAS: {} | allocator: {} | threads 1 | OPENBLAS_CORETYPE={}\n", rt.blas, rt.allocator,
             ct ? ct : "(unset)");
  const double r256 = SgemmRate(256, 256, 256), r1024 = SgemmRate(1024, 1024, 1024);
  const double roof = std::max(r256, r1024);
  fmt::print("sgemm single thread: {:.1f} GFLOP/s (256^3), {:.1f} GFLOP/s (1024^3); roofline uses {:.1f}\n", r256,
             r1024, roof);
  struct Case {
    const char* name;
    const char* task;
    int obs, act;
    std::vector<int> hidden;
    double target;        // torch: fraction of the roofline on the standard FLOPs
    double fused_target;  // fused: fraction of the roofline on the needed FLOPs
  };
  const Case cases[] = {{"hopper [256,256]", "hopper", 11, 3, {256, 256}, 0.70, 0.88},
                        {"idp [64,64]", "inverted_double_pendulum", 11, 1, {64, 64}, 0.22, 0.68}};
  if (profile_only) {
    const bool has_bf16 = !obspace::CpuBf16Units().empty();
    for (const Case& c : cases) PrintProfile(c.name, c.task, c.hidden, train_steps, has_bf16);
    return 0;
  }
  if (!engine_only) {
  // Torch backend (the reference), as before (the fused backend's sections
  // below use its OpenBLAS kernel, as before; the engine section compares kernels).
  fmt::print("\n{:<18} {:>10} {:>10} {:>11} {:>13} {:>10} {:>9}  {}\n", "networks", "MFLOP std", "updates/s",
             "roofline/s", "frac (std)", "frac need", "target", "");
  std::vector<double> torch_ups;
  for (const Case& c : cases) {
    const Flops f = UpdateFlops(256, c.obs, c.act, c.hidden);
    const double ups = UpdatesPerSecond("torch", c.obs, c.act, c.hidden, updates);
    torch_ups.push_back(ups);
    const double roof_ups = roof * 1e9 / f.standard;
    const double frac = ups / roof_ups;
    const double frac_needed = ups * f.needed / (roof * 1e9);
    fmt::print("{:<18} {:>10.1f} {:>10.1f} {:>11.1f} {:>13.3f} {:>10.3f} {:>9.2f}  {}\n", c.name, f.standard / 1e6,
               ups, roof_ups, frac, frac_needed, c.target, frac >= c.target ? "ok" : "MISSED");
  }
  // Fused backend: targets on the needed FLOPs (what it computes).
  fmt::print("\n{:<18} {:>10} {:>10} {:>11} {:>13} {:>10} {:>9}  {}\n", "fused backend", "MFLOP need",
             "updates/s", "roofline/s", "vs torch", "frac need", "target", "");
  std::vector<double> fused_ups;
  for (size_t i = 0; i < std::size(cases); ++i) {
    const Case& c = cases[i];
    const Flops f = UpdateFlops(256, c.obs, c.act, c.hidden);
    const double ups = UpdatesPerSecond("fused", c.obs, c.act, c.hidden, updates);
    fused_ups.push_back(ups);
    const double roof_ups = roof * 1e9 / f.needed;
    const double frac_needed = ups / roof_ups;
    fmt::print("{:<18} {:>10.1f} {:>10.1f} {:>11.1f} {:>12.2f}x {:>10.3f} {:>9.2f}  {}\n", c.name, f.needed / 1e6, ups,
               roof_ups, ups / torch_ups[i], frac_needed, c.fused_target,
               frac_needed >= c.fused_target ? "ok" : "MISSED");
  }
  fmt::print("\n{:<18} {:>14} {:>16} {:>14}\n", "acting (1 obs)", "fast path us", "LibTorch fwd us", "fused us");
  for (const Case& c : cases) {
    fmt::print("{:<18} {:>14.2f} {:>16.2f} {:>14.2f}\n", c.name, ActLatencyUs("torch", c.obs, c.act, c.hidden),
               TorchActLatencyUs(c.obs, c.act, c.hidden), ActLatencyUs("fused", c.obs, c.act, c.hidden));
  }
  // End to end (env step + acting + replay + one update per step) against the
  // update-only rate of the same backend, measured again right before.
  for (const char* backend : {"torch", "fused"}) {
    fmt::print("\n{:<18} {:>14} {:>12} {:>8}  {}\n", std::string("end to end ") + backend, "train steps/s",
               "updates/s", "ratio", "target >= 0.95");
    for (const Case& c : cases) {
      const double ups = UpdatesPerSecond(backend, c.obs, c.act, c.hidden, updates);
      const double sps = TrainStepsPerSecond(backend, c.task, c.hidden, train_steps);
      fmt::print("{:<18} {:>14.1f} {:>12.1f} {:>8.3f}  {}\n", c.name, sps, ups, sps / ups,
                 sps / ups >= 0.95 ? "ok" : "MISSED");
    }
  }
  // Lockstep: S agents updated together on this core; all agents' updates (and
  // env steps) per second against one agent's, both measured here.
  constexpr int kS = 8;  // lockstep group size (also in the engine section)
  fmt::print("\n{:<18} {:>14} {:>16} {:>8} {:>9}  {}\n", fmt::format("lockstep S={}", kS), "seed-updates/s",
             "single upd/s", "ratio", "target", "");
  for (const Case& c : cases) {
    const double single = UpdatesPerSecond("fused", c.obs, c.act, c.hidden, updates);
    const double together = LockstepUpdatesPerSecond(kS, c.obs, c.act, c.hidden, std::max(1, updates / kS * 2));
    const bool judged = c.hidden[0] == 64;
    fmt::print("{:<18} {:>14.1f} {:>16.1f} {:>8.3f} {:>9}  {}\n", c.name, together, single, together / single,
               judged ? "1.50" : "-", judged ? (together / single >= 1.5 ? "ok" : "MISSED") : "");
  }
  fmt::print("\n{:<18} {:>14} {:>16} {:>8}\n", fmt::format("lockstep S={} e2e", kS), "seed-steps/s",
             "single steps/s", "ratio");
  for (const Case& c : cases) {
    const double single = TrainStepsPerSecond("fused", c.task, c.hidden, std::max(1, train_steps / 3));
    const double together = TrainStepsPerSecond("fused", c.task, c.hidden, std::max(1, train_steps / 3 / kS), kS);
    fmt::print("{:<18} {:>14.1f} {:>16.1f} {:>8.3f}\n", c.name, together, single, together / single);
  }
  }  // !engine_only
  // The engine's GEMM kernels (issue 30): peak rates at 256^3 and end-to-end
  // training steps/s of each path, all in this run on this core.
  const bool has_bf16 = !obspace::CpuBf16Units().empty();
  fmt::print("\nGEMM layer 256^3 single thread: openblas {:.1f} GFLOP/s, onednn fp32 {:.1f}, onednn bf16 {} (CPU: {})\n",
             SgemmRate(256, 256, 256), LayerRate("onednn", "fp32", 256, 256, 256),
             has_bf16 ? fmt::format("{:.1f}", LayerRate("onednn", "bf16", 256, 256, 256)) : std::string("n/a"),
             obspace::CpuMatrixUnits());
  fmt::print("\n{:<18} {:>16} {:>16} {:>16}\n", "end to end", "openblas-fp32", "onednn-fp32", "onednn-bf16");
  std::vector<std::pair<double, double>> ratios;
  for (const Case& c : cases) {
    std::vector<std::pair<std::string, std::string>> paths = {{"openblas", "fp32"}, {"onednn", "fp32"}};
    if (has_bf16) paths.push_back({"onednn", "bf16"});
    const std::vector<double> r = InterleavedStepsPerSecond(c.task, c.hidden, train_steps, paths);
    const double ob = r[0], of = r[1], bf = has_bf16 ? r[2] : 0.0;
    fmt::print("{:<18} {:>16.1f} {:>16.1f} {:>16}\n", c.name, ob, of, has_bf16 ? fmt::format("{:.1f}", bf) : "n/a");
    ratios.push_back({of / ob, bf / ob});
  }
  // Lockstep on oneDNN: S learners interleaved on this core (rl/lockstep.h;
  // each keeps its own products, so the matrices stay as they are) against
  // one learner, end to end; and what batching S seeds' products into one
  // call would give at the GEMM level (rates with operands already in the
  // precision).
  constexpr int kS = 8;
  fmt::print("\n{:<18} {:>10} {:>14} {:>14} {:>8}\n", fmt::format("lockstep S={}", kS), "path", "seed-steps/s",
             "single steps/s", "ratio");
  for (const Case& c : cases) {
    for (const char* precision : {"fp32", "bf16"}) {
      if (std::string(precision) == "bf16" && !has_bf16) continue;
      const int seg = std::max(1, train_steps / 3);
      const double single = TrainStepsPerSecond("fused", c.task, c.hidden, seg, 1, "onednn", precision);
      const double together = TrainStepsPerSecond("fused", c.task, c.hidden, std::max(1, seg / kS), kS, "onednn", precision);
      fmt::print("{:<18} {:>10} {:>14.1f} {:>14.1f} {:>7.2f}x\n", c.name, std::string("onednn-") + precision, together,
                 single, together / single);
    }
  }
  fmt::print("\n{:<18} {:>10} {:>12} {:>14} {:>8}  {}\n", "batched GEMM", "precision", "S=1 GFLOP/s",
             fmt::format("S={} GFLOP/s", kS), "ratio", "(one [S,m,k] x [S,k,n] call, m = batch 256)");
  for (const auto& [n, k] : std::vector<std::pair<int, int>>{{256, 256}, {64, 64}}) {
    for (const char* precision : {"fp32", "bf16"}) {
      if (std::string(precision) == "bf16" && !has_bf16) continue;
      const double one = BatchedRate(precision, 1, 256, n, k), many = BatchedRate(precision, kS, 256, n, k);
      fmt::print("{:<18} {:>10} {:>12.1f} {:>14.1f} {:>7.2f}x\n", fmt::format("256x{}x{}", n, k), precision, one,
                 many, many / one);
    }
  }
  auto bf16_text = [&](double r) { return has_bf16 ? fmt::format("{:.2f}x", r) : std::string("n/a"); };
  fmt::print("engine: isa {}{} | [256,256] onednn-fp32 {:.2f}x bf16 {} | [64,64] onednn-fp32 {:.2f}x bf16 {} "
             "(end-to-end steps/s over openblas-fp32, same run)\n",
             OneDnnIsa("fp32"), has_bf16 ? ", bf16 " + OneDnnIsa("bf16") : "", ratios[0].first,
             bf16_text(ratios[0].second), ratios[1].first, bf16_text(ratios[1].second));
  if (rerun) {
    fmt::print("\n--- the same run with OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset ---\n\n");
    std::fflush(stdout);
    unsetenv("OPENBLAS_CORETYPE");
    unsetenv("OPENBLAS_L2_SIZE");
    args.push_back(nullptr);
    execv("/proc/self/exe", args.data());
    fmt::print(stderr, "sac_bench: could not re-execute itself for --both\n");
    return 1;
  }
  return 0;
}
