// Replay buffer of transitions, preallocated, float32, ring-ordered.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "obspace/util/rng.h"

namespace obspace {

class TensorArchive;

// A minibatch gathered into contiguous row-major arrays (B rows each).
struct Batch {
  int size = 0;
  int obs_dim = 0, act_dim = 0;
  std::vector<float> obs, next_obs, actions, rewards, terminated;  // (B x obs_dim) ...(B)
  // The critic's observations (an asymmetric critic): B x critic_dim each;
  // critic_dim 0 = the critic sees obs / next_obs (empty vectors).
  int critic_dim = 0;
  std::vector<float> critic_obs, critic_next_obs;

  void Resize(int b, int obs_d, int act_d, int critic_d = 0);
  // The critic's rows: critic_obs (or obs when critic_dim is 0), and their width.
  const float* CriticObs() const { return critic_dim ? critic_obs.data() : obs.data(); }
  const float* CriticNextObs() const { return critic_dim ? critic_next_obs.data() : next_obs.data(); }
  int critic_width() const { return critic_dim ? critic_dim : obs_dim; }
};

class ReplayBuffer {
 public:
  // `critic_dim` > 0: every transition also keeps the critic's observation
  // and next observation (an asymmetric critic); 0: the critic reads obs.
  ReplayBuffer(int64_t capacity, int obs_dim, int act_dim, int critic_dim = 0);

  // Stores one transition. `terminated` (not truncated) stops bootstrapping.
  // The critic's rows are required when critic_dim > 0 and ignored otherwise.
  void Add(std::span<const float> obs, std::span<const float> action, double reward,
           std::span<const float> next_obs, bool terminated, std::span<const float> critic_obs = {},
           std::span<const float> critic_next_obs = {});

  // Samples `batch.size` indices uniformly with replacement (SB3) into `batch`.
  void Sample(Rng& rng, Batch& batch) const;

  int64_t size() const { return full_ ? capacity_ : pos_; }
  int64_t capacity() const { return capacity_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }
  int critic_dim() const { return critic_dim_; }

  // Checkpoint entries rb_obs, rb_next_obs, rb_actions, rb_rewards,
  // rb_terminated (the filled rows), rb_cursor {pos, full}, and with a
  // critic dimension rb_critic_obs, rb_critic_next_obs.
  void Save(TensorArchive& ar) const;
  // Puts saved rows back in time order. With the same capacity the physical
  // layout and cursor are the saved ones, so minibatch indices (and the whole
  // run) match an uninterrupted one exactly; with another capacity (a resumed
  // run that trains longer) the newest rows that fit are kept. Throws
  // std::invalid_argument for rows of other dimensions.
  void Load(const TensorArchive& ar);

  // Raw storage (only the first size() rows are meaningful).
  const std::vector<float>& obs() const { return obs_; }
  const std::vector<float>& actions() const { return actions_; }
  const std::vector<float>& terminated() const { return terminated_; }
  int64_t pos() const { return pos_; }
  bool full() const { return full_; }

 private:
  int64_t capacity_;
  int obs_dim_, act_dim_, critic_dim_;
  std::vector<float> obs_, next_obs_, actions_, rewards_, terminated_;
  std::vector<float> critic_obs_, critic_next_obs_;  // capacity x critic_dim (empty without)
  int64_t pos_ = 0;
  bool full_ = false;
};

}  // namespace obspace
