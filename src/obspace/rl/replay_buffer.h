// Replay buffer of transitions, preallocated, float32, ring-ordered.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "obspace/util/rng.h"

namespace obspace {

// A minibatch gathered into contiguous row-major arrays (B rows each).
struct Batch {
  int size = 0;
  int obs_dim = 0, act_dim = 0;
  std::vector<float> obs, next_obs, actions, rewards, terminated;  // (B x obs_dim) ...(B)

  void Resize(int b, int obs_d, int act_d);
};

class ReplayBuffer {
 public:
  ReplayBuffer(int64_t capacity, int obs_dim, int act_dim);

  // Stores one transition. `terminated` (not truncated) stops bootstrapping.
  void Add(std::span<const float> obs, std::span<const float> action, double reward,
           std::span<const float> next_obs, bool terminated);

  // Samples `batch.size` indices uniformly with replacement (SB3) into `batch`.
  void Sample(Rng& rng, Batch& batch) const;

  int64_t size() const { return full_ ? capacity_ : pos_; }
  int64_t capacity() const { return capacity_; }
  int obs_dim() const { return obs_dim_; }
  int act_dim() const { return act_dim_; }

  // Raw storage, for checkpoints (only the first size() rows are meaningful).
  std::vector<float>& obs() { return obs_; }
  std::vector<float>& next_obs() { return next_obs_; }
  std::vector<float>& actions() { return actions_; }
  std::vector<float>& rewards() { return rewards_; }
  std::vector<float>& terminated() { return terminated_; }
  int64_t pos() const { return pos_; }
  bool full() const { return full_; }
  void set_cursor(int64_t pos, bool full) { pos_ = pos; full_ = full; }

 private:
  int64_t capacity_;
  int obs_dim_, act_dim_;
  std::vector<float> obs_, next_obs_, actions_, rewards_, terminated_;
  int64_t pos_ = 0;
  bool full_ = false;
};

}  // namespace obspace
