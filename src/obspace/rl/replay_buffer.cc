#include "obspace/rl/replay_buffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace obspace {

void Batch::Resize(int b, int obs_d, int act_d) {
  size = b;
  obs_dim = obs_d;
  act_dim = act_d;
  obs.resize(static_cast<size_t>(b) * obs_d);
  next_obs.resize(static_cast<size_t>(b) * obs_d);
  actions.resize(static_cast<size_t>(b) * act_d);
  rewards.resize(b);
  terminated.resize(b);
}

ReplayBuffer::ReplayBuffer(int64_t capacity, int obs_dim, int act_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim) {
  if (capacity < 1) throw std::invalid_argument("replay capacity " + std::to_string(capacity) + " must be >= 1");
  obs_.resize(static_cast<size_t>(capacity) * obs_dim);
  next_obs_.resize(static_cast<size_t>(capacity) * obs_dim);
  actions_.resize(static_cast<size_t>(capacity) * act_dim);
  rewards_.resize(capacity);
  terminated_.resize(capacity);
}

void ReplayBuffer::Add(std::span<const float> obs, std::span<const float> action, double reward,
                       std::span<const float> next_obs, bool terminated) {
  std::copy(obs.begin(), obs.end(), obs_.begin() + pos_ * obs_dim_);
  std::copy(next_obs.begin(), next_obs.end(), next_obs_.begin() + pos_ * obs_dim_);
  std::copy(action.begin(), action.end(), actions_.begin() + pos_ * act_dim_);
  rewards_[pos_] = static_cast<float>(reward);
  terminated_[pos_] = terminated ? 1.0f : 0.0f;
  if (++pos_ == capacity_) {
    pos_ = 0;
    full_ = true;
  }
}

void ReplayBuffer::Sample(Rng& rng, Batch& batch) const {
  const uint64_t n = static_cast<uint64_t>(size());
  if (n == 0) throw std::logic_error("ReplayBuffer::Sample on an empty buffer");
  batch.obs_dim = obs_dim_;
  batch.act_dim = act_dim_;
  for (int b = 0; b < batch.size; ++b) {
    const int64_t i = static_cast<int64_t>(rng.Next() % n);
    std::copy_n(obs_.begin() + i * obs_dim_, obs_dim_, batch.obs.begin() + b * obs_dim_);
    std::copy_n(next_obs_.begin() + i * obs_dim_, obs_dim_, batch.next_obs.begin() + b * obs_dim_);
    std::copy_n(actions_.begin() + i * act_dim_, act_dim_, batch.actions.begin() + b * act_dim_);
    batch.rewards[b] = rewards_[i];
    batch.terminated[b] = terminated_[i];
  }
}

}  // namespace obspace
