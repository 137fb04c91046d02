// The SAC learner backend interface: networks, acting and the update.
//
// The learn loop (rl/learner.h) owns the env, the replay buffer and all
// bookkeeping; a backend owns the actor, the twin critics and their targets,
// the temperature and the optimizers. A faster CPU backend or a CUDA build
// plugs in here without touching the loop.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "obspace/rl/config.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/util/rng.h"

namespace torch::serialize {
class OutputArchive;
class InputArchive;
}  // namespace torch::serialize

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

class SacBackend {
 public:
  virtual ~SacBackend() = default;

  // Writes an action in [-1, 1]^act_dim (before scaling to the action box):
  // tanh(mean) when deterministic, else tanh(mean + std * N(0,1)) with noise
  // from `rng`. Inference mode: no dropout, no autograd.
  virtual void Act(std::span<const float> obs, bool deterministic, Rng& rng, std::span<float> action) = 0;

  // One SAC update on a minibatch.
  virtual UpdateStats Update(const Batch& batch) = 0;

  // Full learner state (networks, targets, optimizers, temperature, RNG).
  virtual void Save(torch::serialize::OutputArchive& ar) const = 0;
  virtual void Load(torch::serialize::InputArchive& ar) = 0;
  // Actor only (what `obspace play` needs).
  virtual void LoadActor(torch::serialize::InputArchive& ar) = 0;

  virtual int64_t num_updates() const = 0;
  virtual std::string name() const = 0;
};

// Builds the backend named by cfg.backend; networks initialized from `seed`.
std::unique_ptr<SacBackend> MakeSacBackend(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed);

}  // namespace obspace
