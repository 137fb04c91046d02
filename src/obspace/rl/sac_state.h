// The whole learned state of a SAC backend as plain data, the same for every
// backend: what crosses between backends (tests, checkpoints of either
// backend loaded into the other).
#pragma once

#include <cstdint>
#include <vector>

namespace obspace {

// Adam moments of one optimizer, flat in the order of its parameters, and the
// step count (LibTorch keeps one per parameter; all of them advance together).
struct AdamMoments {
  std::vector<float> m, v;  // exp_avg, exp_avg_sq; zeros before the first step
  int64_t step = 0;         // steps taken (0 = no state yet)
};

// Every parameter flattened in LibTorch's parameter order:
//   actor:  trunk.fc0.weight, trunk.fc0.bias, ..., mu.weight, mu.bias, log_std.weight, log_std.bias
//   critic: q1.fc0.weight, q1.fc0.bias, ..., q1.out.weight, q1.out.bias, q2.(same)
// (weights row-major [out x in], as torch::nn::Linear stores them).
struct SacState {
  std::vector<float> actor, critic, critic_target;
  AdamMoments actor_opt, critic_opt;
  float log_alpha = 0.0f;
  AdamMoments alpha_opt;  // one element
  int64_t num_updates = 0;
};

}  // namespace obspace
