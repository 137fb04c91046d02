// The initial state of a SAC learner without LibTorch: the same numbers
// LibTorch draws for our networks (torch::nn::Linear's default
// initialization after torch::manual_seed(seed), in TorchSac's order), so
// the fused engine starts exactly where the LibTorch backend starts.
#pragma once

#include <cstdint>

#include "obspace/rl/config.h"
#include "obspace/rl/sac_state.h"

namespace obspace {

// Actor, critics (target = critic), zero Adam moments, log_alpha from
// sac.ent_coef or sac.init_temperature. Equal to TorchSac(cfg, obs_dim,
// act_dim, seed, critic_obs_dim).ExportState(), element for element
// (tests/rl/sac_init_test.cc). critic_obs_dim > 0: the critics' observation
// width (an asymmetric critic); 0: obs_dim.
//
// What LibTorch 1.13 does, reproduced here:
// - torch::manual_seed(seed) seeds its CPU generator, an MT19937 seeded with
//   the low 32 bits of seed;
// - each Linear(in, out) draws its weight, then its bias, as
//   uniform_(-b, b) with b = 1/sqrt(in) (kaiming_uniform_ with a = sqrt(5)
//   gives sqrt(3) * sqrt(2 / 6) / sqrt(in) for the weight);
// - a float uniform_ takes one 32-bit draw per element, keeps its low 24
//   bits, x = bits * 2^-24 (a double), and returns x * (to - from) + from
//   computed in double (to - from a float difference), rounded to float;
// - modules are built actor (trunk layers, mu, log_std), critic (q1 layers
//   with its output layer, then q2), then the target critic, whose draws are
//   overwritten by the critic's values.
SacState InitialSacState(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed, int critic_obs_dim = 0);

}  // namespace obspace
