// The SAC learner backend interface: networks, acting and the update.
//
// The learn loop (rl/learner.h) owns the env, the replay buffer and all
// bookkeeping; a backend owns the actor, the twin critics and their targets,
// the temperature and the optimizers. Two backends implement it: "torch"
// (LibTorch autograd, the reference) and "fused" (the same update written
// directly over OpenBLAS, rl/fused_sac.h). A CUDA build would plug in here
// without touching the loop.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/rl/sac_state.h"
#include "obspace/rl/step_profile.h"
#include "obspace/util/rng.h"

namespace obspace {

// Losses and temperature after one update.
struct UpdateStats {
  double critic_loss = 0.0;
  double actor_loss = 0.0;
  double alpha = 0.0;       // entropy coefficient used in this update
  double alpha_loss = 0.0;
  double q_mean = 0.0;      // mean of Q1 on the batch
  double entropy = 0.0;     // -mean log pi on the batch
};

// The random draws of one update, supplied from outside (equivalence tests):
// keep masks (0/1) of the actor's input dropout, B x obs_dim, and the
// reparameterization noise, B x act_dim, for the target step (next_obs) and
// the actor step (obs). Masks are ignored (and may be empty) when dropout is 0.
struct UpdateNoise {
  std::vector<float> mask_next, eps_next, mask_cur, eps_cur;
};

class SacBackend {
 public:
  virtual ~SacBackend() = default;

  // Writes an action in [-1, 1]^act_dim (before scaling to the action box):
  // tanh(mean) when deterministic, else tanh(mean + std * N(0,1)) with noise
  // from `rng`. Inference mode: no dropout, no autograd.
  virtual void Act(std::span<const float> obs, bool deterministic, Rng& rng, std::span<float> action) = 0;

  // One SAC update on a minibatch.
  virtual UpdateStats Update(const Batch& batch) = 0;
  // The same update with the given noise instead of the backend's own draws
  // (the backend's generator is not advanced).
  virtual UpdateStats UpdateWithNoise(const Batch& batch, const UpdateNoise& noise) = 0;

  // Networks, optimizer moments, temperature and update count as plain data
  // (not the generator). Import throws std::invalid_argument on other sizes.
  virtual SacState ExportState() const = 0;
  virtual void ImportState(const SacState& state) = 0;

  // The backend's own random stream (update noise, dropout masks) as opaque
  // bytes, for checkpoints; Set throws std::invalid_argument on bytes of
  // another size. Checkpoints: rl/sac_archive.h.
  virtual std::string GeneratorState() const = 0;
  virtual void SetGeneratorState(const std::string& bytes) = 0;

  virtual int64_t num_updates() const = 0;
  virtual std::string name() const = 0;
  // The matmul kernel and precision for provenance ("GEMM onednn fp32
  // brg:avx512_core"); "" for the kernels of runs before 2026-12-19 (fused
  // OpenBLAS fp32, LibTorch), whose provenance lines stay as they were.
  virtual std::string EngineText() const { return ""; }
  // Where the update's time goes, added to p when not null (sac_bench
  // --profile); backends that do not break it down ignore it.
  virtual void set_profile(StepProfile* p) { (void)p; }
  // The gates method's group lasso (config lasso_groups): the proximal step
  // on each group's columns of the actor's first layer (and of both critics'
  // first layer when `critics`): columns *= max(0, 1 - tau[g] / their norm).
  // Backends without it throw std::logic_error.
  virtual void ShrinkInputGroups(const std::vector<std::vector<int>>& groups, const std::vector<double>& tau,
                                 bool critics) {
    (void)groups, (void)tau, (void)critics;
    throw std::logic_error("the " + name() + " backend has no input-group lasso (lasso_groups): use sac.backend=fused");
  }
};

// Builds the backend named by cfg.backend ("fused" or "torch"); networks
// initialized from `seed` (identically for both backends). critic_obs_dim > 0
// gives the critics observations of their own width (an asymmetric critic:
// Batch::critic_obs); 0 = the actor's. "fused" is always
// there; "torch" only in programs built with LibTorch that registered it
// (torch/torch_backend.h: the obspace-torch binary, the tests). Throws
// std::invalid_argument naming the backend and what to run instead.
std::unique_ptr<SacBackend> MakeSacBackend(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed,
                                           int critic_obs_dim = 0);

// Makes a backend available to MakeSacBackend under `name`.
using SacBackendFactory = std::function<std::unique_ptr<SacBackend>(const SacConfig& cfg, int obs_dim, int act_dim,
                                                                      uint64_t seed, int critic_obs_dim)>;
void RegisterSacBackend(const std::string& name, SacBackendFactory factory);

// Whether MakeSacBackend can build `name` in this program.
bool SacBackendAvailable(const std::string& name);

}  // namespace obspace
