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

  // Checkpoint entries rb_obs, rb_next_obs, rb_actions, rb_rewards,
  // rb_terminated (the filled rows) and rb_cursor {pos, full}.
  void Save(TensorArchive& ar) const;
  // Puts saved rows back in time order. With the same capacity the physical
  // layout and cursor are the saved ones, so minibatch indices (and the whole
  // run) match an uninterrupted one exactly; with another capacity (a resumed
  // run that trains longer) the newest rows that fit are kept. Throws
  // std::invalid_argument for rows of other dimensions.
  void Load(const TensorArchive& ar);

  // Raw storage (only the first size() rows are meaningful).
  const std::vector<float>& obs() const { return obs_; }
  const std::vector<float>& terminated() const { return terminated_; }
  int64_t pos() const { return pos_; }
  bool full() const { return full_; }

 private:
  int64_t capacity_;
  int obs_dim_, act_dim_;
  std::vector<float> obs_, next_obs_, actions_, rewards_, terminated_;
  int64_t pos_ = 0;
  bool full_ = false;
};

}  // namespace obspace
