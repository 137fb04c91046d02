// SAC with automatic entropy adjustment written directly over OpenBLAS: the
// update of TorchSac (torch/torch_sac.h, the reference) with hand-written
// backward passes, fused elementwise loops and every buffer preallocated.
// No allocation, no dispatch and no autograd inside Update or Act.
//
// Layout (row-major throughout):
//   actor:  trunk Linear+ReLU layers, then both heads as one [2A x H] matrix
//           (rows 0..A-1 = mu, A..2A-1 = log_std) so the heads are one GEMM;
//   critic: the first layers of q1 and q2 as one [2H0 x (O+A)] matrix (one
//           GEMM, output B x 2H0, q1 in columns 0..H0-1), later layers as two
//           GEMMs on the column blocks (lda = 2H), twin biases side by side.
// Each network's parameters live in one 64-byte aligned array, so an Adam
// step or a Polyak step is one loop. ExportState/ImportState translate to
// LibTorch's parameter order (SacState), which is also how checkpoints store
// them (rl/sac_archive.h), so checkpoints of either backend load in either.
// Nothing here needs LibTorch.
//
// Random numbers: the fused backend draws its dropout masks and eps from its
// own obspace::Rng (seeded from `seed`), not from LibTorch's generator. A run
// resumed on the same backend is bit-identical; a checkpoint of the other
// backend continues with this backend's own stream (not bit-identical to
// continuing on the other backend).
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <vector>

#include "obspace/rl/gemm.h"
#include "obspace/rl/backend.h"

namespace obspace {


// A fixed-size float array, 64-byte aligned and zero-initialized.
class AlignedFloats {
 public:
  AlignedFloats() = default;
  explicit AlignedFloats(size_t n);
  float* data() { return p_.get(); }
  const float* data() const { return p_.get(); }
  size_t size() const { return n_; }

 private:
  struct Free {
    void operator()(float* p) const { std::free(p); }
  };
  std::unique_ptr<float[], Free> p_;
  size_t n_ = 0;
};

class FusedSac final : public SacBackend {
 public:
  // Initial weights are those of TorchSac(cfg, obs_dim, act_dim, seed,
  // critic_obs_dim). critic_obs_dim > 0: the critics read observations of
  // that width (Batch::critic_obs, an asymmetric critic); 0: the actor's.
  FusedSac(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim = 0);

  void Act(std::span<const float> obs, bool deterministic, Rng& rng, std::span<float> action) override;
  UpdateStats Update(const Batch& batch) override;
  UpdateStats UpdateWithNoise(const Batch& batch, const UpdateNoise& noise) override;
  SacState ExportState() const override;
  void ImportState(const SacState& state) override;
  std::string GeneratorState() const override;
  void SetGeneratorState(const std::string& bytes) override;
  int64_t num_updates() const override { return num_updates_; }
  std::string name() const override { return "fused"; }
  std::string EngineText() const override {
    return GemmProvenance("fused", GemmKernelName(gemm_.kernel()), GemmPrecisionName(gemm_.precision()));
  }

  void set_profile(StepProfile* p) override {
    profile_ = p;
    gemm_.set_profile(p);
  }

  void ShrinkInputGroups(const std::vector<std::vector<int>>& groups, const std::vector<double>& tau,
                         bool critics) override;

  // The generator of the update's dropout masks and eps.
  const Rng& noise_rng() const { return rng_; }

 private:
  // A block of parameters at `torch_off` in LibTorch's flat order and at
  // `fused_off` in the fused array.
  struct Segment {
    size_t torch_off, fused_off, n;
  };
  struct Adam {
    AlignedFloats m, v;
    int64_t step = 0;
  };

  void BuildLayout();
  void Reserve(int rows);  // (re)sizes the batch buffers; only when a larger batch arrives
  std::vector<float> ToTorch(const float* fused, const std::vector<Segment>& segs, size_t n) const;
  void FromTorch(const std::vector<float>& torch_order, const std::vector<Segment>& segs, size_t n, float* fused,
                 const char* what) const;

  // The update on noise already in mask_next_, eps_next_, mask_cur_, eps_cur_.
  UpdateStats UpdateCore(const Batch& batch);
  // Actor forward (train mode) on B rows of `obs`, dropout with `mask` when
  // enabled; leaves activations in ha_ and the heads in heads_.
  void ActorForward(const float* obs, const float* mask, int B);
  // Squashed sample from heads_ with noise eps: actions to a (row stride lda),
  // log probs to logp_; with `for_grad`, also keeps std*eps and the clamp mask.
  void Sample(const float* eps, int B, float* a, int lda, bool for_grad);
  // Twin critic `P` (critic_ or target_) on xc_ = [critic obs, act]: activations in
  // hc_, outputs in q1_, q2_.
  void CriticForward(const float* P, int B);
  // Backward of the twin critic from dq1_, dq2_: with weight gradients into
  // critic_g_ (critic step), or only to the action input into da_ (actor step).
  void CriticBackwardWeights(int B);
  void CriticBackwardToAction(int B);
  // Backward of the actor from dheads_, weight gradients into actor_g_.
  void ActorBackward(int B);

  SacConfig cfg_;
  StepProfile* profile_ = nullptr;
  Gemm gemm_;  // every batch GEMM of the update (sac.gemm, sac.precision)
  int obs_dim_, act_dim_;
  int critic_obs_dim_;  // C: the critics' observation width (obs_dim_ unless asymmetric)
  std::vector<int> hidden_;
  int L_;  // hidden layers
  double target_entropy_;
  Rng rng_;
  uint64_t seed_;

  // Parameter layout (offsets into the fused arrays).
  std::vector<size_t> aw_, ab_;  // actor trunk weight / bias per layer
  size_t ahw_ = 0, ahb_ = 0;     // actor heads [2A x H], [2A]
  size_t actor_size_ = 0, actor_torch_size_ = 0;
  std::vector<std::vector<size_t>> cw_;  // critic weights [layer][twin] (layer 0: one [2H0 x (C+A)] block)
  std::vector<size_t> cb_;               // critic twin biases per layer [2 H_l]
  size_t cwo_[2] = {0, 0}, cbo_ = 0;     // output weights per twin [H], output biases [2]
  size_t critic_size_ = 0, critic_torch_size_ = 0;
  std::vector<Segment> actor_segs_, critic_segs_;
  std::vector<std::pair<size_t, size_t>> actor_acc_, critic_acc_;  // gradient ranges accumulated (zeroed per backward)

  // Parameters, gradients, optimizer state.
  AlignedFloats actor_, critic_, target_;
  AlignedFloats actor_g_, critic_g_;
  Adam actor_opt_, critic_opt_;
  float log_alpha_ = 0.0f;
  float la_m_ = 0.0f, la_v_ = 0.0f;
  int64_t la_step_ = 0;
  int64_t num_updates_ = 0;

  // Batch buffers (rows_ rows).
  int rows_ = 0;
  AlignedFloats xa_;                      // dropped-out actor input, B x O
  const float* x_in_ = nullptr;           // the actor input of the last forward
  std::vector<AlignedFloats> ha_, dha_;   // actor activations / gradients, B x H_l
  AlignedFloats heads_, dheads_;          // B x 2A
  AlignedFloats std_eps_, in_range_;      // B x A: exp(ls) * eps, clamp mask (1 inside [min, max])
  AlignedFloats logp_;                    // B
  AlignedFloats s_ls_, s_u_, s_t_, s_sp_; // Sample scratch, B x A: clamped log std, u, function values, softplus
  std::vector<double> bm_;                // Box-Muller scratch (FillNormal)
  AlignedFloats xc_;                      // critic input [critic obs, act], B x (C+A)
  std::vector<AlignedFloats> hc_, dhc_;   // critic activations / gradients, B x 2H_l
  AlignedFloats q1_, q2_, dq1_, dq2_, y_; // B
  AlignedFloats da_;                      // d loss / d action, B x A
  AlignedFloats mask_next_, mask_cur_;    // B x O
  AlignedFloats eps_next_, eps_cur_;      // B x A
  // Act scratch.
  AlignedFloats act_h0_, act_h1_, act_heads_;
};

}  // namespace obspace
