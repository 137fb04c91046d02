#include "obspace/rl/replay_buffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "obspace/util/tensor_archive.h"

namespace obspace {

void Batch::Resize(int b, int obs_d, int act_d, int critic_d) {
  size = b;
  obs_dim = obs_d;
  act_dim = act_d;
  critic_dim = critic_d;
  critic_obs.resize(static_cast<size_t>(b) * critic_d);
  critic_next_obs.resize(static_cast<size_t>(b) * critic_d);
  obs.resize(static_cast<size_t>(b) * obs_d);
  next_obs.resize(static_cast<size_t>(b) * obs_d);
  actions.resize(static_cast<size_t>(b) * act_d);
  rewards.resize(b);
  terminated.resize(b);
}

ReplayBuffer::ReplayBuffer(int64_t capacity, int obs_dim, int act_dim, int critic_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim), critic_dim_(critic_dim) {
  if (capacity < 1) throw std::invalid_argument("replay capacity " + std::to_string(capacity) + " must be >= 1");
  if (critic_dim < 0) throw std::invalid_argument("critic dimension " + std::to_string(critic_dim) + " must be >= 0");
  critic_obs_.resize(static_cast<size_t>(capacity) * critic_dim);
  critic_next_obs_.resize(static_cast<size_t>(capacity) * critic_dim);
  obs_.resize(static_cast<size_t>(capacity) * obs_dim);
  next_obs_.resize(static_cast<size_t>(capacity) * obs_dim);
  actions_.resize(static_cast<size_t>(capacity) * act_dim);
  rewards_.resize(capacity);
  terminated_.resize(capacity);
}

void ReplayBuffer::Add(std::span<const float> obs, std::span<const float> action, double reward,
                       std::span<const float> next_obs, bool terminated, std::span<const float> critic_obs,
                       std::span<const float> critic_next_obs) {
  if (critic_dim_ > 0) {
    if (static_cast<int>(critic_obs.size()) != critic_dim_ || static_cast<int>(critic_next_obs.size()) != critic_dim_) {
      throw std::invalid_argument("ReplayBuffer::Add: the critic's observations have " +
                                  std::to_string(critic_obs.size()) + " and " + std::to_string(critic_next_obs.size()) +
                                  " entries, the buffer keeps " + std::to_string(critic_dim_));
    }
    std::copy(critic_obs.begin(), critic_obs.end(), critic_obs_.begin() + pos_ * critic_dim_);
    std::copy(critic_next_obs.begin(), critic_next_obs.end(), critic_next_obs_.begin() + pos_ * critic_dim_);
  }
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
  if (batch.critic_dim != critic_dim_) batch.Resize(batch.size, obs_dim_, act_dim_, critic_dim_);
  const int64_t cd = critic_dim_;
  for (int b = 0; b < batch.size; ++b) {
    const int64_t i = static_cast<int64_t>(rng.Next() % n);
    if (cd > 0) {
      std::copy_n(critic_obs_.begin() + i * cd, cd, batch.critic_obs.begin() + b * cd);
      std::copy_n(critic_next_obs_.begin() + i * cd, cd, batch.critic_next_obs.begin() + b * cd);
    }
    std::copy_n(obs_.begin() + i * obs_dim_, obs_dim_, batch.obs.begin() + b * obs_dim_);
    std::copy_n(next_obs_.begin() + i * obs_dim_, obs_dim_, batch.next_obs.begin() + b * obs_dim_);
    std::copy_n(actions_.begin() + i * act_dim_, act_dim_, batch.actions.begin() + b * act_dim_);
    batch.rewards[b] = rewards_[i];
    batch.terminated[b] = terminated_[i];
  }
}

void ReplayBuffer::Save(TensorArchive& ar) const {
  const int64_t n = size();
  ar.PutF32("rb_obs", std::span<const float>(obs_.data(), n * obs_dim_));
  ar.PutF32("rb_next_obs", std::span<const float>(next_obs_.data(), n * obs_dim_));
  ar.PutF32("rb_actions", std::span<const float>(actions_.data(), n * act_dim_));
  ar.PutF32("rb_rewards", std::span<const float>(rewards_.data(), n));
  ar.PutF32("rb_terminated", std::span<const float>(terminated_.data(), n));
  ar.PutI64("rb_cursor", std::vector<int64_t>{pos_, full_ ? 1 : 0});
  if (critic_dim_ > 0) {
    ar.PutF32("rb_critic_obs", std::span<const float>(critic_obs_.data(), n * critic_dim_));
    ar.PutF32("rb_critic_next_obs", std::span<const float>(critic_next_obs_.data(), n * critic_dim_));
  }
}

void ReplayBuffer::Load(const TensorArchive& ar) {
  const auto cursor = ar.I64("rb_cursor");
  const auto r_obs = ar.F32("rb_obs");
  const auto r_next = ar.F32("rb_next_obs");
  const auto r_act = ar.F32("rb_actions");
  const auto r_rew = ar.F32("rb_rewards");
  const auto r_term = ar.F32("rb_terminated");
  const int64_t rows = static_cast<int64_t>(r_rew.size());
  const int64_t od = obs_dim_, ad = act_dim_, cd = critic_dim_;
  std::vector<float> r_cobs, r_cnext;
  if (cd > 0) {
    r_cobs = ar.F32("rb_critic_obs");
    r_cnext = ar.F32("rb_critic_next_obs");
  }
  if (static_cast<int64_t>(r_obs.size()) != rows * od || static_cast<int64_t>(r_next.size()) != rows * od ||
      static_cast<int64_t>(r_act.size()) != rows * ad || static_cast<int64_t>(r_term.size()) != rows ||
      static_cast<int64_t>(r_cobs.size()) != rows * cd || static_cast<int64_t>(r_cnext.size()) != rows * cd) {
    throw std::invalid_argument("the saved replay buffer has other dimensions (" + std::to_string(rows) +
                                " rows) than this one (obs " + std::to_string(od) + ", action " +
                                std::to_string(ad) + ", critic " + std::to_string(cd) + ")");
  }
  const int64_t saved_pos = cursor.at(0);
  const bool saved_full = cursor.at(1) != 0;
  const bool same_layout = rows <= capacity_ && (!saved_full || rows == capacity_);
  const int64_t keep = std::min<int64_t>(rows, capacity_);
  for (int64_t k = 0; k < keep; ++k) {
    // k-th oldest kept row; the oldest saved row is at saved_pos when the ring was full.
    const int64_t age = rows - keep + k;
    const int64_t src = same_layout ? k : (saved_full ? (saved_pos + age) % rows : age);
    std::copy_n(r_obs.begin() + src * od, od, obs_.begin() + k * od);
    std::copy_n(r_next.begin() + src * od, od, next_obs_.begin() + k * od);
    std::copy_n(r_act.begin() + src * ad, ad, actions_.begin() + k * ad);
    if (cd > 0) {
      std::copy_n(r_cobs.begin() + src * cd, cd, critic_obs_.begin() + k * cd);
      std::copy_n(r_cnext.begin() + src * cd, cd, critic_next_obs_.begin() + k * cd);
    }
    rewards_[k] = r_rew[src];
    terminated_[k] = r_term[src];
  }
  if (same_layout) {
    pos_ = saved_pos;
    full_ = saved_full;
  } else {
    pos_ = keep % capacity_;
    full_ = keep == capacity_;
  }
}

}  // namespace obspace
