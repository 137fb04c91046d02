#include "obspace/rl/backend.h"

#include <stdexcept>

#include "obspace/rl/fused_sac.h"
#include "obspace/rl/torch_sac.h"

namespace obspace {

std::unique_ptr<SacBackend> MakeSacBackend(const SacConfig& cfg, int obs_dim, int act_dim, uint64_t seed) {
  if (cfg.backend == "fused") return std::make_unique<FusedSac>(cfg, obs_dim, act_dim, seed);
  if (cfg.backend == "torch") return std::make_unique<TorchSac>(cfg, obs_dim, act_dim, seed);
  throw std::invalid_argument("unknown SAC backend '" + cfg.backend + "'; valid backends: fused, torch");
}

}  // namespace obspace
